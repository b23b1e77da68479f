// Which robot classes a program takes compiled from gafro::io instead of instantiating them in each unit.
#pragma once

/// GAFRO_EXTERN_ROBOTS is 1 when the double-precision robot classes (Joint, Link, System, Manipulator with 6, 7 and a
/// run-time number of joints, holdingJointsOffChain) are declared `extern template` by their headers, so that the
/// units including them do not instantiate their member functions again: gafro::io holds them, compiled once with
/// the library's flags (src/robot/). Linking gafro::io defines GAFRO_COMPILED_ROBOTS for its users, which turns
/// this on; it is off for the header-only gafro::gafro (which has no compiled part to take them from). Define
/// GAFRO_NO_COMPILED_ROBOTS in a unit to instantiate them there after all, with that unit's own optimisation flags.
/// Flags that change Eigen's alignment (-march=native with AVX: 32-byte fixed-size vectors) must match gafro::io's
/// either way, as for any library passing Eigen types: the robot files' readers hand a System to the program.
/// Other scalars (float, automatic differentiation) and other numbers of joints are always instantiated where they
/// are used; the member templates too.
#if defined(GAFRO_COMPILED_ROBOTS) && !defined(GAFRO_NO_COMPILED_ROBOTS)
#define GAFRO_EXTERN_ROBOTS 1
#else
#define GAFRO_EXTERN_ROBOTS 0
#endif
