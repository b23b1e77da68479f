// The customisation point for hand-written product kernels: Multivector's evaluation uses
// ProductKernel<kind, lhs, rhs, T>::evaluate instead of the per-blade term lists when both operands are
// stored multivectors of the kernel's blades and a specialisation says it is available. A kernel computes
// exactly what the term lists compute. The conformal algebra's kernels (motor products) are in
// cga/MotorKernels.hpp, which every versor header includes.
#pragma once

#include <gafro/algebra/Blades.hpp>
#include <gafro/algebra/CayleyTable.hpp>

namespace gafro::detail
{
    /// No kernel: products are evaluated blade by blade from their term lists.
    template <ProductKind kind, BladeMask lhs, BladeMask rhs, class T>
    struct ProductKernel
    {
        static constexpr bool available = false;
    };

}  // namespace gafro::detail
