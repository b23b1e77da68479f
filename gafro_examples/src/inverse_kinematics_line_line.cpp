// Tutorial 13 (line - line): inverse kinematics of the Franka Emika Panda, the approach axis of the tool onto a line.
//
// The approach axis of the tool is brought onto a target line, oriented: the residual (d - d*, m - m*)
// compares the unit directions and the moments, so the target is built with the direction of the moved
// tool axis. Coincidence of two lines is four constraints (the six residual components are tied by
// |d| = 1 and d.m = 0); the rotation about the axis and the position of the TCP along it are free.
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
    using Target = Line<double>;

    // The tool: the approach axis, the tool z axis through the TCP, in the end-effector frame.
    const Eigen::Vector3d tool_origin(0.0, 0.0, 0.0), tool_axis(0.0, 0.0, 1.0);

    struct Task
    {
        Line<double> tool{ Point<double>(tool_origin), Point<double>(Eigen::Vector3d(tool_origin + 0.1 * tool_axis)) };
        Eigen::Vector3d a, b, u;  // two points of the target line and its unit direction
        Target target;
        std::string incidence_label = "max(angle between the directions, distance between the lines)";

        Task(const Robot &robot, const Vector7 &q_reference)
        {
            const Line<double> moved = robot.getEEMotor(q_reference).apply(tool);
            u = moved.getDirection();
            const Eigen::Vector3d origin = moved.getClosestPointToOrigin();
            a = origin - 0.2 * u;
            b = origin + 0.3 * u;
            target = Line<double>(Point<double>(a), Point<double>(b));
        }

        void print() const
        {
            std::cout << "tool line in the EE frame: " << tool << ", direction " << str(tool.getDirection()) << "\n";
            std::cout << "target line through " << str(a) << " and " << str(b) << ": " << target << "\n";
        }

        void checkTarget(ErrorLog &log) const
        {
            log.add("target line's direction", maxAbsDiff(target.getDirection(), u));
            log.add("target line's closest point to the origin lies on it", distanceFromLine(target.getClosestPointToOrigin(), a, u));
            log.add("tool line's direction in the EE frame", maxAbsDiff(tool.getDirection(), tool_axis));
        }

        /// The angle between the directions of the moved tool line (through ee * a along R d) and the target
        /// line, in [0, pi] (oriented lines: opposite directions count as pi), and the distance between the
        /// lines: for skew lines |(a* - a).(d x d*)| / |d x d*|, for (nearly) parallel ones the distance of
        /// the target line from the tool line at the TCP.
        double incidenceError(const Eigen::Isometry3d &ee, bool verbose = false) const
        {
            const Eigen::Vector3d p = ee * tool_origin, d = ee.linear() * tool_axis;
            const Eigen::Vector3d normal = d.cross(u);
            const double angle = std::atan2(normal.norm(), d.dot(u));
            const Eigen::Vector3d foot = a + u * u.dot(p - a);  // the target line's point nearest to the TCP
            const double distance = normal.norm() > 1e-6 ? std::abs((a - p).dot(normal)) / normal.norm() : distanceFromLine(foot, p, d);
            if (verbose)
            {
                std::cout << "moved tool line through " << str(p) << " along " << str(d) << ": angle " << angle << " rad, distance "
                          << distance << " m\n";
            }
            return std::max(angle, distance);
        }
    };
}  // namespace
// ---- (end of the task) ----

int main()
{
    return runInverseKinematicsExample<Task>("inverse_kinematics_line_line");
}
