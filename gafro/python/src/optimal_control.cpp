// Optimal control: the weights of the shooting problem's cost, the result of box-FDDP, solveOptimalControl towards a
// SingleManipulatorTarget and ModelPredictiveControl, for the fixed-size Franka Emika Panda (FrankaEmikaRobot). The
// solver runs in optimal_control_panda.cpp (optimal_control.hpp).
#include "optimal_control.hpp"
#include "bindings.hpp"
#include "system_interface.hpp"

#include <algorithm>

namespace gafro_python
{
    namespace
    {
        /// The fields of ShootingCostWeights, settable by keyword.
        const std::vector<std::string> &weightNames()
        {
            static const std::vector<std::string> names = { "control",       "state_position",     "state_velocity",
                                                            "joint_limits",  "joint_limit_margin", "running_task",
                                                            "terminal_task", "terminal_velocity" };
            return names;
        }

        /// ShootingCostWeights(**kwargs): the defaults with the fields given by keyword; a ValueError names an unknown one.
        ShootingCostWeights weightsOf(const py::kwargs &kwargs)
        {
            ShootingCostWeights w;
            py::object self = py::cast(w);
            const auto &names = weightNames();
            for (const auto &[key, value] : kwargs)
            {
                const std::string name = key.cast<std::string>();
                if (std::find(names.begin(), names.end(), name) == names.end())
                {
                    std::string list;
                    for (const auto &n : names)
                    {
                        list += (list.empty() ? "" : ", ") + n;
                    }
                    throw py::value_error("ShootingCostWeights: no weight '" + name + "'; the weights are " + list);
                }
                self.attr(name.c_str()) = value;
            }
            return self.cast<ShootingCostWeights>();
        }

        ShootingCostWeights weightsOrDefault(py::handle weights)
        {
            if (weights.is_none())
            {
                return ShootingCostWeights{};
            }
            if (!py::isinstance<ShootingCostWeights>(weights))
            {
                throw py::type_error("weights: expected ShootingCostWeights or None, got " + describe(weights));
            }
            return weights.cast<ShootingCostWeights>();
        }

        /// The horizon, time step, weights and gravity of the problem (checked by ManipulatorShootingProblem: ValueError).
        ShootingProblemOptions controlOptions(int nodes, double dt, py::handle weights, py::handle gravity)
        {
            ShootingProblemOptions options;
            options.nodes = nodes;
            options.dt = dt;
            options.weights = weightsOrDefault(weights);
            options.gravity = toGravity(gravity);
            return options;
        }

        /// A ValueError unless the optimal control is compiled for the manipulator.
        void requireOptimalControl(const AnyManipulator &m, const char *function)
        {
            if (!hasOptimalControl(m))
            {
                throw py::value_error(std::string(function) +
                                      ": optimal control is compiled for the FrankaEmikaRobot (the fixed-size Panda, "
                                      "7 joints); got a manipulator of " +
                                      std::to_string(m.dof()) + " joints" +
                                      (m.dof() == 7 ? " of run-time size (gafro.Manipulator): use gafro.FrankaEmikaRobot()" : ""));
            }
        }

        /// The task argument: a SingleManipulatorTarget made for the manipulator.
        const PyTarget &controlTask(const std::shared_ptr<const AnyManipulator> &manipulator, py::handle target, const char *function)
        {
            if (!py::isinstance<PyTarget>(target))
            {
                throw py::type_error("target: expected a SingleManipulatorTarget, got " + describe(target));
            }
            const PyTarget &task = target.cast<const PyTarget &>();
            if (task.manipulator != manipulator)
            {
                throw py::value_error(std::string(function) + ": the SingleManipulatorTarget was made for another manipulator");
            }
            return task;
        }

        /// x0 = (q, v), shape (2 dof,); None: at rest at the named configuration "ready".
        Eigen::VectorXd initialState(const AnyManipulator &m, py::handle x0)
        {
            const Eigen::Index n = m.dof();
            if (!x0.is_none())
            {
                return toVectorX(x0, 2 * n, "x0");
            }
            const Eigen::VectorXd ready = m.system().getNamedConfiguration("ready");
            if (ready.size() != n)
            {
                throw py::value_error("x0: the named configuration 'ready' has " + std::to_string(ready.size()) + " entries, not " +
                                      std::to_string(n));
            }
            Eigen::VectorXd x = Eigen::VectorXd::Zero(2 * n);
            x.head(n) = ready;
            return x;
        }

        /// A ValueError unless `value` (an iteration count) is >= 0.
        void requireCount(int value, const char *argument)
        {
            if (value < 0)
            {
                throw py::value_error(std::string(argument) + ": expected a count >= 0, got " + std::to_string(value));
            }
        }

        OptimalControlSolution solveControl(const PyManipulator &manipulator, py::object target, py::object x0, int nodes, double dt,
                                            py::object weights, int max_iterations, py::object gravity)
        {
            const AnyManipulator &m = *manipulator.impl;
            requireOptimalControl(m, "solveOptimalControl");
            const PyTarget &task = controlTask(manipulator.impl, target, "solveOptimalControl");
            const Eigen::VectorXd x = initialState(m, x0);
            const ShootingProblemOptions options = controlOptions(nodes, dt, weights, gravity);
            requireCount(max_iterations, "max_iterations");
            gafro::BoxFddpOptions<double> solver;
            solver.max_iterations = max_iterations;
            py::gil_scoped_release release;
            return solveOptimalControl(m, task.tool, task.target, x, options, solver);
        }

        /// The time of each phase of a solve, in seconds.
        py::dict timingsOf(const gafro::OptimalControlTimings &timings)
        {
            py::dict d;
            d["calc"] = timings.calc;
            d["calc_diff"] = timings.calc_diff;
            d["backward_pass"] = timings.backward_pass;
            d["forward_pass"] = timings.forward_pass;
            return d;
        }

        std::string controlResultText(const OptimalControlSolution &s)
        {
            return std::string("OptimalControlResult(status ") + gafro::toString(s.status) + ", iterations " + std::to_string(s.iterations) +
                   ", cost " + number(s.cost) + ", gap " + number(s.gap) + ", residual " + number(s.residual) + ", nodes " +
                   std::to_string(s.us.rows()) + ")";
        }

        /// ShootingCostWeights: the weights of the terms of the cost.
        void bindCostWeights(py::module_ &m)
        {
            using W = ShootingCostWeights;
            py::class_<W> weights(m, "ShootingCostWeights",
                                  "The weights of the terms of the shooting problem's cost, each 0.5 w |r|^2 at a node; the defaults are "
                                  "meant to be used as they are (reaching with the Panda from rest within one second).");
            weights.def(py::init([](py::kwargs kwargs) { return weightsOf(kwargs); }),
                        "The defaults, with any weight given by keyword: ShootingCostWeights(terminal_task=1e5).");
            weights.def_readwrite("control", &W::control, "Running nodes: r = u - g(q), the torques beyond gravity compensation (default 1e-4).");
            weights.def_readwrite("state_position", &W::state_position, "Every node: r = q - q_reference, the posture kept (default 1e-3).");
            weights.def_readwrite("state_velocity", &W::state_velocity, "Every node: r = v - v_reference (default 1e-3).");
            weights.def_readwrite("joint_limits", &W::joint_limits,
                                  "Every node: each joint's distance beyond the band joint_limit_margin inside its limits (default 1e6).");
            weights.def_readwrite("joint_limit_margin", &W::joint_limit_margin, "The width of that band, radians or metres (default 0.05).");
            weights.def_readwrite("running_task", &W::running_task, "Running nodes: the task residual (default 0.1).");
            weights.def_readwrite("terminal_task", &W::terminal_task, "The terminal node: the task residual, the reach (default 1e4).");
            weights.def_readwrite("terminal_velocity", &W::terminal_velocity, "The terminal node: r = v, at rest at the end (default 10).");
            weights.def(
              "__repr__",
              [](const W &w) {
                  return "ShootingCostWeights(control=" + number(w.control) + ", state_position=" + number(w.state_position) +
                         ", state_velocity=" + number(w.state_velocity) + ", joint_limits=" + number(w.joint_limits) +
                         ", joint_limit_margin=" + number(w.joint_limit_margin) + ", running_task=" + number(w.running_task) +
                         ", terminal_task=" + number(w.terminal_task) + ", terminal_velocity=" + number(w.terminal_velocity) + ")";
              },
              "ShootingCostWeights(weight=value, ...) of every weight.");
        }

        /// OptimalControlResult: the solve of solveOptimalControl and of a tick of ModelPredictiveControl.
        void bindControlResult(py::module_ &m)
        {
            using R = OptimalControlSolution;
            py::class_<R> result(m, "OptimalControlResult",
                                 "The result of box-FDDP: status, iterations, costs, xs, us, cost, gap, feasible, residual, timings.");
            result.def_property_readonly(
              "status", [](const R &r) { return std::string(gafro::toString(r.status)); },
              "How the solve ended: 'converged', 'iteration limit', 'stalled' or 'invalid input'.");
            result.def_readonly("iterations", &R::iterations, "The iterations run.");
            result.def_readonly("costs", &R::costs, "The cost of the warm start, then after each iteration (a list).");
            result.def_property_readonly(
              "xs", [](const R &r) { return numpyOrder(r.xs); }, "The states (q, v), one row per node: shape (nodes + 1, 2 dof).");
            result.def_property_readonly(
              "us", [](const R &r) { return numpyOrder(r.us); }, "The torques, within the effort limits, one row per interval: shape (nodes, dof).");
            result.def_readonly("cost", &R::cost, "The cost of xs and us.");
            result.def_readonly("gap", &R::gap, "The largest coefficient of the gaps f(x_k, u_k) - x_{k+1}: 0 once a full step was taken.");
            result.def_readonly("feasible", &R::feasible, "Whether every gap is closed.");
            result.def_readonly("residual", &R::residual, "|r| of the task at the last state (metres for a point onto a primitive).");
            result.def_property_readonly(
              "timings", [](const R &r) { return timingsOf(r.timings); },
              "The wall-clock seconds of each phase, summed over the iterations: {'calc', 'calc_diff', 'backward_pass', 'forward_pass'}.");
            result.def("converged", &R::converged, "Whether status is 'converged'.");
            result.def("__repr__", &controlResultText,
                       "OptimalControlResult(status ..., iterations ..., cost ..., gap ..., residual ..., nodes ...).");
        }

        void bindControlSolver(py::module_ &m)
        {
            m.def("solveOptimalControl", &solveControl, py::arg("manipulator"), py::arg("target"), py::arg("x0") = py::none(), py::arg("nodes") = 100,
                  py::arg("dt") = 0.01, py::arg("weights") = py::none(), py::arg("max_iterations") = 50, py::arg("gravity") = py::none(),
                  "Box-FDDP on the shooting problem of the manipulator's torque-driven dynamics (semi-implicit Euler over `nodes` steps of "
                  "`dt` seconds) that brings the task of `target`, a SingleManipulatorTarget made for this manipulator, to zero at the "
                  "last node, with the torques within the effort limits; from the task's warm start (its inverse kinematics). x0: the "
                  "initial state (q, v), shape (2 dof,), None for rest at 'ready'; weights: ShootingCostWeights or None; gravity: shape "
                  "(3,), None for (0, 0, -9.81). The FrankaEmikaRobot only (ValueError otherwise). Returns an OptimalControlResult.");
        }

        /// ModelPredictiveControl of Python: the controller and the pair of primitive types it was made for.
        struct PyModelPredictiveControl
        {
            std::shared_ptr<const AnyManipulator> manipulator;
            std::unique_ptr<AnyModelPredictiveControl> control;
            std::size_t tool_index = 0;
            std::size_t target_index = 0;
            /// "Point onto Sphere".
            std::string pair;
        };

        PyModelPredictiveControl makeController(const PyManipulator &manipulator, py::object target, py::object x0, int nodes, double dt,
                                                py::object weights, py::object gravity, int iterations_per_tick, int first_tick_iterations)
        {
            const AnyManipulator &m = *manipulator.impl;
            requireOptimalControl(m, "ModelPredictiveControl");
            const PyTarget &task = controlTask(manipulator.impl, target, "ModelPredictiveControl");
            requireCount(iterations_per_tick, "iterations_per_tick");
            requireCount(first_tick_iterations, "first_tick_iterations");
            ModelPredictiveControlOptions options;
            options.iterations_per_tick = iterations_per_tick;
            options.first_tick_iterations = first_tick_iterations;
            PyModelPredictiveControl c;
            c.manipulator = manipulator.impl;
            c.control = makeModelPredictiveControl(manipulator.impl, task.tool, task.target, initialState(m, x0),
                                                   controlOptions(nodes, dt, weights, gravity), options);
            c.tool_index = task.tool.index();
            c.target_index = task.target.index();
            c.pair = std::string(toolName(task.tool)) + " onto " + targetName(task.target);
            return c;
        }

        /// ModelPredictiveControl.step: the task must be of the pair the controller was made for.
        Eigen::VectorXd controllerStep(PyModelPredictiveControl &c, py::object x, py::object target)
        {
            const PyTarget &task = controlTask(c.manipulator, target, "ModelPredictiveControl.step");
            if (task.tool.index() != c.tool_index || task.target.index() != c.target_index)
            {
                throw py::value_error("ModelPredictiveControl.step: the controller was made for a task of a " + c.pair + ", got " +
                                      toolName(task.tool) + " onto " + targetName(task.target));
            }
            const Eigen::VectorXd state = toVectorX(x, 2 * c.manipulator->dof(), "x");
            return c.control->step(state, task.tool, task.target);
        }

        void bindModelPredictiveControl(py::module_ &m)
        {
            using C = PyModelPredictiveControl;
            py::class_<C> cls(m, "ModelPredictiveControl",
                              "Receding-horizon control with box-FDDP: each step sets the measured state and the task, shifts the previous "
                              "solution by one node, runs a few iterations from it and returns the first torques.");
            cls.def(py::init(&makeController), py::arg("manipulator"), py::arg("target"), py::arg("x0") = py::none(), py::arg("nodes") = 100,
                    py::arg("dt") = 0.01, py::arg("weights") = py::none(), py::arg("gravity") = py::none(), py::arg("iterations_per_tick") = 1,
                    py::arg("first_tick_iterations") = 20,
                    "The controller of the manipulator (a FrankaEmikaRobot; ValueError otherwise) towards `target`, a "
                    "SingleManipulatorTarget made for it; x0: the reference state of the state term, shape (2 dof,), None for rest at "
                    "'ready'; nodes, dt, weights and gravity as for solveOptimalControl; iterations_per_tick: the iterations of each "
                    "step after the first, first_tick_iterations those of the first (from rest).");
            cls.def("step", &controllerStep, py::arg("x"), py::arg("target"),
                    "One tick: the torques to apply now, shape (dof,), within the effort limits. x: the measured state (q, v), shape (2 "
                    "dof,); target: the task now, a SingleManipulatorTarget of the same tool and target types as at construction "
                    "(ValueError otherwise).");
            cls.def(
              "getLastResult", [](const C &c) { return c.control->lastResult(); }, "The solve of the last step, an OptimalControlResult.");
            cls.def(
              "ticks", [](const C &c) { return c.control->ticks(); }, "The number of steps since construction or reset().");
            cls.def(
              "reset", [](C &c) { c.control->reset(); }, "Forgets the previous solution: the next step starts from rest, as the first.");
            cls.def(
              "__repr__", [](const C &c) { return "ModelPredictiveControl(" + c.pair + ", " + std::to_string(c.control->ticks()) + " ticks)"; },
              "ModelPredictiveControl(Tool onto Target, n ticks).");
        }
    }  // namespace

    void bindOptimalControl(py::module_ &m)
    {
        bindCostWeights(m);
        bindControlResult(m);
        bindControlSolver(m);
        bindModelPredictiveControl(m);
    }

}  // namespace gafro_python
