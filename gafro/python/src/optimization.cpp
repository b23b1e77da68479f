// Inverse kinematics: the options, the results, pose targets, the primitive targets of SingleManipulatorTarget and
// batches of pose problems.
#include "bindings.hpp"
#include "system_interface.hpp"

namespace gafro_python
{
    int targetResidualSize(const ToolPrimitive &tool, const TargetPrimitive &target)
    {
        return std::visit(
          [](const auto &a, const auto &b) {
              return gafro::detail::TargetResidual<double, std::remove_cvref_t<decltype(a)>, std::remove_cvref_t<decltype(b)>>::size();
          },
          tool, target);
    }

    const char *toolName(const ToolPrimitive &tool)
    {
        static constexpr const char *names[] = { "Point", "Line", "Plane" };
        return names[tool.index()];
    }

    const char *targetName(const TargetPrimitive &target)
    {
        static constexpr const char *names[] = { "Point", "Line", "PointPair", "Circle", "Plane", "Sphere" };
        return names[target.index()];
    }

    namespace
    {
        using Options = InverseKinematicsOptions;
        using Status = gafro::InverseKinematicsStatus;

        std::string supportedPairs()
        {
            std::string list;
            for (const auto &tool : { ToolPrimitive(gafro::Point<double>()), ToolPrimitive(gafro::Line<double>()), ToolPrimitive(gafro::Plane<double>()) })
            {
                for (const auto &target : { TargetPrimitive(gafro::Point<double>()), TargetPrimitive(gafro::Line<double>()),
                                            TargetPrimitive(gafro::PointPair<double>()), TargetPrimitive(gafro::Circle<double>()),
                                            TargetPrimitive(gafro::Plane<double>()), TargetPrimitive(gafro::Sphere<double>()) })
                {
                    if (targetResidualSize(tool, target) > 0)
                    {
                        list += (list.empty() ? "" : ", ") + std::string(toolName(tool)) + "/" + targetName(target);
                    }
                }
            }
            return list;
        }

        ToolPrimitive toTool(py::handle value)
        {
            if (py::isinstance<gafro::Point<double>>(value))
            {
                return value.cast<gafro::Point<double>>();
            }
            if (py::isinstance<gafro::Line<double>>(value))
            {
                return value.cast<gafro::Line<double>>();
            }
            if (py::isinstance<gafro::Plane<double>>(value))
            {
                return value.cast<gafro::Plane<double>>();
            }
            throw py::type_error("tool: expected a Point, Line or Plane (in the end-effector frame), got " + describe(value));
        }

        TargetPrimitive toTarget(py::handle value)
        {
            if (py::isinstance<gafro::Point<double>>(value))
            {
                return value.cast<gafro::Point<double>>();
            }
            if (py::isinstance<gafro::Line<double>>(value))
            {
                return value.cast<gafro::Line<double>>();
            }
            if (py::isinstance<gafro::PointPair<double>>(value))
            {
                return value.cast<gafro::PointPair<double>>();
            }
            if (py::isinstance<gafro::Circle<double>>(value))
            {
                return value.cast<gafro::Circle<double>>();
            }
            if (py::isinstance<gafro::Plane<double>>(value))
            {
                return value.cast<gafro::Plane<double>>();
            }
            if (py::isinstance<gafro::Sphere<double>>(value))
            {
                return value.cast<gafro::Sphere<double>>();
            }
            throw py::type_error("target: expected a Point, Line, PointPair, Circle, Plane or Sphere, got " + describe(value));
        }

        Options optionsOrDefault(py::handle options)
        {
            if (options.is_none())
            {
                return Options{};
            }
            if (!py::isinstance<Options>(options))
            {
                throw py::type_error("options: expected InverseKinematicsOptions or None, got " + describe(options));
            }
            return options.cast<Options>();
        }

        /// The fields of InverseKinematicsOptions, settable by keyword.
        const std::vector<std::string> &optionNames()
        {
            static const std::vector<std::string> names = { "max_iterations", "tolerance",     "initial_damping", "max_step",
                                                            "restarts",       "progress_window", "far_residual",  "max_damping",
                                                            "max_damping_far", "min_relative_decrease", "min_relative_decrease_far",
                                                            "joint_limit_margin", "seed" };
            return names;
        }

        std::string resultRepresentation(const InverseKinematicsSolution &s)
        {
            std::string q;
            for (Eigen::Index i = 0; i < s.q.size(); ++i)
            {
                q += (i ? ", " : "") + number(s.q(i));
            }
            return std::string("InverseKinematicsResult(status ") + gafro::toString(s.status) + ", iterations " + std::to_string(s.iterations) +
                   ", residual " + number(s.residual) + ", restarts " + std::to_string(s.restarts) + ", q [" + q + "])";
        }

        gafro::Motor<double> toTargetMotor(py::handle target)
        {
            if (py::isinstance<gafro::Motor<double>>(target))
            {
                return target.cast<gafro::Motor<double>>();
            }
            return gafro::Motor<double>(toEigen<4, 4>(target, "target"));
        }

        InverseKinematicsSolution solve(const PyManipulator &manipulator, py::object target, py::object q0, py::object options)
        {
            const AnyManipulator &m = *manipulator.impl;
            auto start = toArray(q0, "q0");
            requireShape(start, { m.dof() }, "q0");
            const Options o = optionsOrDefault(options);
            if (py::isinstance<PyTarget>(target))
            {
                const PyTarget &t = target.cast<const PyTarget &>();
                if (t.manipulator != manipulator.impl)
                {
                    throw py::value_error("solveInverseKinematics: the SingleManipulatorTarget was made for another manipulator");
                }
                py::gil_scoped_release release;
                return m.solvePrimitive(t.tool, t.target, start.data(), o);
            }
            const gafro::Motor<double> pose = toTargetMotor(target);
            py::gil_scoped_release release;
            return m.solvePose(pose, start.data(), o);
        }

        /// InverseKinematicsOptions(**kwargs): the defaults with the fields given by keyword; a ValueError names an unknown one.
        Options optionsOf(const py::kwargs &kwargs)
        {
            Options o;
            py::object self = py::cast(o);
            for (const auto &[key, value] : kwargs)
            {
                const std::string name = key.cast<std::string>();
                const auto &names = optionNames();
                if (std::find(names.begin(), names.end(), name) == names.end())
                {
                    std::string list;
                    for (const auto &n : names)
                    {
                        list += (list.empty() ? "" : ", ") + n;
                    }
                    throw py::value_error("InverseKinematicsOptions: no option '" + name + "'; the options are " + list);
                }
                self.attr(name.c_str()) = value;
            }
            return self.cast<Options>();
        }

        /// solveInverseKinematicsBatch: the shapes of targets and q0 are checked first, then the targets converted.
        InverseKinematicsBatch solveBatch(const PyManipulator &manipulator, py::object targets, py::object q0, py::object options)
        {
            const AnyManipulator &mm = *manipulator.impl;
            // The shapes first, then the values.
            std::optional<py::array_t<double, py::array::c_style>> matrices;
            std::vector<py::handle> sequence;
            if (py::isinstance<py::array>(targets))
            {
                matrices = toArray(targets, "targets");
                requireShape(*matrices, { -1, 4, 4 }, "targets");
            }
            else
            {
                for (py::handle t : py::iter(targets))
                {
                    sequence.push_back(t);
                }
            }
            const auto n = static_cast<py::ssize_t>(matrices ? matrices->shape(0) : sequence.size());
            auto start = toArray(q0, "q0");
            const bool shared = start.ndim() == 1;
            requireShape(start, shared ? std::vector<py::ssize_t>{ mm.dof() } : std::vector<py::ssize_t>{ n, mm.dof() }, "q0");
            std::vector<gafro::Motor<double>> motors;
            for (py::ssize_t k = 0; k < n; ++k)
            {
                try
                {
                    if (matrices)
                    {
                        Eigen::Matrix4d matrix;
                        for (int i = 0; i < 16; ++i)
                        {
                            matrix(i / 4, i % 4) = matrices->data()[16 * k + i];
                        }
                        motors.emplace_back(matrix);
                    }
                    else
                    {
                        motors.push_back(toTargetMotor(sequence[k]));
                    }
                }
                catch (const std::invalid_argument &error)
                {
                    throw py::value_error("targets[" + std::to_string(k) + "]: " + error.what());
                }
            }
            const Options o = optionsOrDefault(options);
            py::gil_scoped_release release;
            return mm.solvePoseBatch(motors, start.data(), shared, o);
        }

        /// InverseKinematicsStatus and its names.
        void bindStatus(py::module_ &m)
        {
            py::enum_<Status>(m, "InverseKinematicsStatus", "How a solve ended.")
              .value("converged", Status::converged, "|r| <= tolerance")
              .value("iteration_limit", Status::iteration_limit, "max_iterations reached while the cost was still decreasing")
              .value("stalled", Status::stalled, "the cost stopped decreasing above the tolerance: a local minimum or an unreachable target")
              .value("invalid_input", Status::invalid_input, "q0 not finite or outside the limits, a target that is no motion");
            m.def(
              "toString", [](Status s) { return std::string(gafro::toString(s)); }, py::arg("status"),
              "The name of an InverseKinematicsStatus: 'converged', 'iteration limit', 'stalled' or 'invalid input'.");
        }

        /// InverseKinematicsOptions: the parameters of the solver.
        void bindOptions(py::module_ &m)
        {
            py::class_<Options> options(m, "InverseKinematicsOptions",
                                        "The parameters of the solver; the defaults are meant to be used as they are.");
            options.def(py::init([](py::kwargs kwargs) { return optionsOf(kwargs); }),
                        "The defaults, with any field given by keyword: InverseKinematicsOptions(tolerance=1e-12, restarts=10).");
            options.def_readwrite("max_iterations", &Options::max_iterations, "The most iterations of one start (default 100).");
            options.def_readwrite("tolerance", &Options::tolerance, "Convergence: |r| <= tolerance (default 1e-10).");
            options.def_readwrite(
              "initial_damping", &Options::initial_damping,
              "Initial Levenberg-Marquardt damping, relative to the Gauss-Newton Hessian's largest diagonal entry (default 1e-2).");
            options.def_readwrite("max_step", &Options::max_step,
                                  "Largest change of any joint in one step (radians or metres; default 1): a trust region.");
            options.def_readwrite("restarts", &Options::restarts,
                                  "Further starts when a start does not converge (default 50): the first from the middle of the joint ranges, "
                                  "the others from random configurations within the limits (drawn with seed).");
            options.def_readwrite("progress_window", &Options::progress_window,
                                  "When another start follows, a start still far from the target (|r| > far_residual) that has not halved "
                                  "0.5 |r|^2 over the last progress_window accepted iterations is abandoned (default 2; 0: no progress test).");
            options.def_readwrite("far_residual", &Options::far_residual,
                                  "The |r| above which a start is far from the target (default 1e-3; infinity: no early end).");
            options.def_readwrite("max_damping", &Options::max_damping, "A start has stalled when its damping passes max_damping (default 1e12).");
            options.def_readwrite("max_damping_far", &Options::max_damping_far, "The same while it is far and another start follows (default 1e6).");
            options.def_readwrite("min_relative_decrease", &Options::min_relative_decrease,
                                  "A start has stalled when an accepted step decreased 0.5 |r|^2 by less than this fraction (default 1e-9).");
            options.def_readwrite("min_relative_decrease_far", &Options::min_relative_decrease_far,
                                  "The same fraction while |r| > far_residual, on every start: an unreachable target ends stalled instead of "
                                  "running to max_iterations (default 1e-4).");
            options.def_readwrite("joint_limit_margin", &Options::joint_limit_margin,
                                  "Radians or metres every joint keeps inside its limits (default 0): the solver's box is the limits moved "
                                  "inwards by it, and the start is clamped into that box.");
            options.def_readwrite("seed", &Options::seed, "The seed of the random restarts (an integer >= 0; default 1).");
            options.def(
              "__repr__",
              [](const Options &o) {
                  return "InverseKinematicsOptions(max_iterations=" + std::to_string(o.max_iterations) + ", tolerance=" + number(o.tolerance) +
                         ", initial_damping=" + number(o.initial_damping) + ", max_step=" + number(o.max_step) +
                         ", restarts=" + std::to_string(o.restarts) + ", progress_window=" + std::to_string(o.progress_window) +
                         ", far_residual=" + number(o.far_residual) + ", max_damping=" + number(o.max_damping) +
                         ", max_damping_far=" + number(o.max_damping_far) + ", min_relative_decrease=" + number(o.min_relative_decrease) +
                         ", seed=" + std::to_string(o.seed) + ")";
              },
              "InverseKinematicsOptions(field=value, ...) of every field.");
        }

        /// InverseKinematicsResult and InverseKinematicsBatchResult.
        void bindResults(py::module_ &m)
        {
            py::class_<InverseKinematicsSolution> result(m, "InverseKinematicsResult",
                                                         "The result of solveInverseKinematics: status, q, iterations, residual, restarts.");
            result.def_readonly("status", &InverseKinematicsSolution::status, "How the solve ended, an InverseKinematicsStatus.");
            result.def_property_readonly(
              "q", [](const InverseKinematicsSolution &s) { return numpyOrder(s.q); },
              "The joint vector, shape (dof,) (within the limits, never NaN).");
            result.def_readonly("iterations", &InverseKinematicsSolution::iterations, "Iterations of all starts together.");
            result.def_readonly("residual", &InverseKinematicsSolution::residual,
                                "|r| at q: above the tolerance unless converged, infinite for invalid input.");
            result.def_readonly("restarts", &InverseKinematicsSolution::restarts, "The number of further starts used.");
            result.def("converged", &InverseKinematicsSolution::converged, "Whether status is InverseKinematicsStatus.converged.");
            result.def("__repr__", &resultRepresentation,
                       "InverseKinematicsResult(status ..., iterations ..., residual ..., restarts ..., q [...]).");

            py::class_<InverseKinematicsBatch> batch(m, "InverseKinematicsBatchResult",
                                                     "The results of solveInverseKinematicsBatch, one entry per problem, as arrays.");
            batch.def_property_readonly(
              "status", [](const InverseKinematicsBatch &b) { return py::array_t<int>(static_cast<py::ssize_t>(b.status.size()), b.status.data()); },
              "The statuses as integers: int(InverseKinematicsStatus.converged), ...");
            batch.def_property_readonly(
              "q", [](const InverseKinematicsBatch &b) { return numpyOrder(b.q); }, "The joint vectors, one row per problem: shape (n, dof).");
            batch.def_property_readonly(
              "iterations",
              [](const InverseKinematicsBatch &b) { return py::array_t<int>(static_cast<py::ssize_t>(b.iterations.size()), b.iterations.data()); },
              "The iterations of each problem (all starts together), shape (n,).");
            batch.def_property_readonly(
              "residual",
              [](const InverseKinematicsBatch &b) { return py::array_t<double>(static_cast<py::ssize_t>(b.residual.size()), b.residual.data()); },
              "|r| at each q, shape (n,).");
            batch.def_property_readonly(
              "restarts",
              [](const InverseKinematicsBatch &b) { return py::array_t<int>(static_cast<py::ssize_t>(b.restarts.size()), b.restarts.data()); },
              "The further starts each problem used, shape (n,).");
            batch.def(
              "converged",
              [](const InverseKinematicsBatch &b) {
                  py::array_t<bool> out(static_cast<py::ssize_t>(b.status.size()));
                  for (std::size_t k = 0; k < b.status.size(); ++k)
                  {
                      out.mutable_data()[k] = b.status[k] == static_cast<int>(Status::converged);
                  }
                  return out;
              },
              "A boolean array, shape (n,): which problems converged.");
            batch.def(
              "__len__", [](const InverseKinematicsBatch &b) { return b.status.size(); }, "The number of problems n.");
        }

        /// SingleManipulatorTarget: a tool primitive brought onto a target primitive.
        void bindSingleManipulatorTarget(py::module_ &m)
        {
            py::class_<PyTarget> target(m, "SingleManipulatorTarget",
                                        "A tool primitive (Point, Line or Plane, in the end-effector frame) brought onto a target primitive (in the "
                                        "base frame) by solveInverseKinematics.");
            target.def(py::init([](const PyManipulator &manipulator, py::object tool, py::object target) {
                           PyTarget t{ manipulator.impl, toTool(tool), toTarget(target) };
                           if (targetResidualSize(t.tool, t.target) == 0)
                           {
                               throw py::value_error(std::string("SingleManipulatorTarget: a ") + toolName(t.tool) + " tool has no cost towards a " +
                                                     targetName(t.target) + " target; the pairs are " + supportedPairs());
                           }
                           return t;
                       }),
                       py::arg("manipulator"), py::arg("tool"), py::arg("target"),
                       "manipulator: the Manipulator (FrankaEmikaRobot, UR5, ...) it is for; tool: a Point, Line or Plane in the end-effector "
                       "frame; target: a Point, Line, PointPair, Circle, Plane or Sphere in the base frame. ValueError for a pair without a "
                       "residual (the pairs: Point onto any target, Line onto Point, Line or Plane, Plane onto Plane).");
            target.def_property_readonly(
              "residual_size", [](const PyTarget &t) { return targetResidualSize(t.tool, t.target); },
              "The size of the residual of the tool/target pair (1 to 6).");
            target.def(
              "getTool", [](const PyTarget &t) { return std::visit([](const auto &x) { return py::cast(x); }, t.tool); },
              "The tool primitive (a Point, Line or Plane in the end-effector frame).");
            target.def(
              "getTarget", [](const PyTarget &t) { return std::visit([](const auto &x) { return py::cast(x); }, t.target); },
              "The target primitive (in the base frame).");
            target.def(
              "getError",
              [](const PyTarget &t, py::object q) {
                  auto a = toArray(q, "q");
                  requireShape(a, { t.manipulator->dof() }, "q");
                  Eigen::VectorXd error;
                  t.manipulator->primitiveError(t.tool, t.target, a.data(), error, nullptr);
                  return numpyOrder(error);
              },
              py::arg("q"),
              "The residual r at q (joint positions, shape (dof,)), shape (residual_size,): a Euclidean quantity (metres, or a direction "
              "difference) that is zero exactly when the incidence holds.");
            target.def(
              "getJacobian",
              [](const PyTarget &t, py::object q) {
                  auto a = toArray(q, "q");
                  requireShape(a, { t.manipulator->dof() }, "q");
                  Eigen::VectorXd error;
                  Eigen::MatrixXd jacobian;
                  t.manipulator->primitiveError(t.tool, t.target, a.data(), error, &jacobian);
                  return numpyOrder(jacobian);
              },
              py::arg("q"), "d(residual)/dq at q (shape (dof,)), analytic: shape (residual_size, dof).");
            target.def(
              "getValue",
              [](const PyTarget &t, py::object q) {
                  auto a = toArray(q, "q");
                  requireShape(a, { t.manipulator->dof() }, "q");
                  Eigen::VectorXd error;
                  t.manipulator->primitiveError(t.tool, t.target, a.data(), error, nullptr);
                  return 0.5 * error.squaredNorm();
              },
              py::arg("q"), "The cost 0.5 |r|^2 at q (joint positions, shape (dof,)), a number.");
            target.def(
              "__repr__",
              [](const PyTarget &t) { return std::string("SingleManipulatorTarget(") + toolName(t.tool) + " onto " + targetName(t.target) + ")"; },
              "SingleManipulatorTarget(Tool onto Target).");
        }

        /// solveInverseKinematics and solveInverseKinematicsBatch.
        void bindSolvers(py::module_ &m)
        {
            m.def("solveInverseKinematics", &solve, py::arg("manipulator"), py::arg("target"), py::arg("q0"), py::arg("options") = py::none(),
                  "Bounded Levenberg-Marquardt from q0 towards a target, within the joint limits: a Motor (or a rigid transformation "
                  "matrix, shape (4, 4)) for the pose of the end effector in the base frame, or a SingleManipulatorTarget made for this "
                  "manipulator. q0: the start, shape (dof,); options: InverseKinematicsOptions or None for the defaults. Returns an "
                  "InverseKinematicsResult.");
            m.def("solveInverseKinematicsBatch", &solveBatch, py::arg("manipulator"), py::arg("targets"), py::arg("q0"),
                  py::arg("options") = py::none(),
                  "Solves n pose problems in C++ (without the GIL): targets as an array of rigid transformations, shape (n, 4, 4), or a "
                  "sequence of Motors (or (4, 4) matrices); q0 one start for all, shape (dof,), or one per problem, shape (n, dof); options: "
                  "InverseKinematicsOptions or None. Returns an InverseKinematicsBatchResult.");
        }
    }  // namespace

    void bindOptimization(py::module_ &m)
    {
        bindStatus(m);
        bindOptions(m);
        bindResults(m);
        bindSingleManipulatorTarget(m);
        bindSolvers(m);
    }

}  // namespace gafro_python
