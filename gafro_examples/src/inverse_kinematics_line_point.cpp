// Tutorial 13 (line - point): inverse kinematics of the Franka Emika Panda, the approach axis of the tool through a point.
//
// The approach axis of the tool, a line, is brought through a target point, say an object that the tool is
// to point at (built 25 cm ahead of the TCP): two constraints, the residual the point's offset from the
// tool line. The distance of the TCP from the point along the axis is free, and since the line is
// infinite, the point may as well end up behind the TCP: pointing from behind also satisfies the incidence.
//
// A pose fixes all six degrees of freedom of the end effector (tutorial 12). Many tasks ask for less: a
// point of the tool on a line or a plane, the approach axis through a point. gafro states such a task as
// the incidence of two primitives: a tool primitive, given in the end-effector frame and moved by the
// forward kinematics M(q), and a target primitive in the base frame. SingleManipulatorTarget<T, N, Tool,
// Target> turns the pair into a Euclidean residual that is zero exactly when the incidence holds (the
// table in SingleManipulatorTarget.hpp), with an analytic Jacobian, and solveInverseKinematics minimises
// 0.5 |r|^2 within the joint limits with the same bounded Gauss-Newton / Levenberg-Marquardt iteration
// as for the pose. A task of fewer than six constraints leaves the Panda more redundancy than the pose's
// one degree: the solution is one of many.
//
// The tutorials inverse_kinematics_<tool>_<target> are identical except for the Task below: the tool, the
// target and the Euclidean incidence check. The target is built from the tool moved by the end-effector
// motor of a random configuration, so that it is known to be reachable. The program checks the cost (zero
// at that configuration, its Jacobian against central differences at the start), solves from the "ready"
// configuration, and verifies the solution independently of gafro: the tool moved by the pose of the
// Panda's Denavit-Hartenberg chain (Eigen only) lies on the target, by Euclidean geometry, and the
// solution lies within the joint limits.

#include "inverse_kinematics_example.hpp"

// ---- The task: the tool in the end-effector frame, the target, and the Euclidean incidence check ----
namespace
{
    using Tool = Line<double>;
    using Target = Point<double>;

    // The tool: the approach axis, the tool z axis through the TCP, in the end-effector frame.
    const Eigen::Vector3d tool_origin(0.0, 0.0, 0.0), tool_axis(0.0, 0.0, 1.0);

    struct Task
    {
        Line<double> tool{ Point<double>(tool_origin), Point<double>(Eigen::Vector3d(tool_origin + 0.1 * tool_axis)) };
        Eigen::Vector3d x;  // the target point
        Target target;
        std::string incidence_label = "distance of the target point from the tool line";

        Task(const Robot &robot, const Vector7 &q_reference)
        {
            x = robot.getEEMotor(q_reference).apply(Point<double>(Eigen::Vector3d(tool_origin + 0.25 * tool_axis))).getEuclideanPoint();
            target = Point<double>(x);
        }

        void print() const
        {
            std::cout << "tool line in the EE frame: " << tool << ", direction " << str(tool.getDirection()) << "\n";
            std::cout << "target point: " << target << " at " << str(x) << "\n";
        }

        void checkTarget(ErrorLog &log) const
        {
            log.add("target point's Euclidean point", maxAbsDiff(target.getEuclideanPoint(), x));
            log.add("tool line's direction in the EE frame", maxAbsDiff(tool.getDirection(), tool_axis));
        }

        /// The distance of the target point from the moved tool line (through ee * a along R d).
        double incidenceError(const Eigen::Isometry3d &ee, bool verbose = false) const
        {
            const Eigen::Vector3d a = ee * tool_origin, d = ee.linear() * tool_axis;
            if (verbose)
            {
                std::cout << "moved tool line through " << str(a) << " along " << str(d) << ": the target point lies " << d.dot(x - a)
                          << " m along the axis from the TCP (negative: behind it)\n";
            }
            return distanceFromLine(x, a, d);
        }
    };
}  // namespace
// ---- (end of the task) ----

int main()
{
    return runInverseKinematicsExample<Task>("inverse_kinematics_line_point");
}
