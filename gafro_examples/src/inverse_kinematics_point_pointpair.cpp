// Tutorial 13 (point - pointpair): inverse kinematics of the Franka Emika Panda, a point of the tool onto either point of a pair.
//
// The tool point is brought onto a point pair, a 0-sphere: onto whichever of its two points is nearer, the
// residual p - (the nearer point). Both points of the pair are reachable (the tool point at two random
// configurations); the solver may end at either.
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
    using Tool = Point<double>;
    using Target = PointPair<double>;

    // The tool: a point 5 cm beyond the TCP along the tool z axis, in the end-effector frame. (It lies on
    // the axis of joint 7, which therefore does not move it: q7 keeps its start value.)
    const Eigen::Vector3d tool_offset(0.0, 0.0, 0.05);

    struct Task
    {
        Point<double> tool{ Point<double>(tool_offset) };
        Eigen::Vector3d x, y;  // the two points of the pair
        Target target;
        std::string incidence_label = "distance of p from the nearer point of the pair";

        Task(const Robot &robot, const Vector7 &q_reference)
        {
            x = robot.getEEMotor(q_reference).apply(tool).getEuclideanPoint();
            y = robot.getEEMotor(robot.getRandomConfiguration(std::uint64_t(8))).apply(tool).getEuclideanPoint();
            target = PointPair<double>(Point<double>(x), Point<double>(y));
        }

        void print() const
        {
            std::cout << "tool point in the EE frame: " << tool << "\n";
            std::cout << "target point pair of " << str(x) << " (seed 7) and " << str(y) << " (seed 8): " << target << "\n";
        }

        void checkTarget(ErrorLog &log) const
        {
            const auto [first, second] = target.getPoints();
            log.add("target pair's first point", maxAbsDiff(first.getEuclideanPoint(), x));
            log.add("target pair's second point", maxAbsDiff(second.getEuclideanPoint(), y));
        }

        /// The distance of the moved tool point p from the nearer point of the pair.
        double incidenceError(const Eigen::Isometry3d &ee, bool verbose = false) const
        {
            const Eigen::Vector3d p = ee * tool_offset;
            const double to_x = (p - x).norm(), to_y = (p - y).norm();
            if (verbose)
            {
                std::cout << "moved tool point p = " << str(p) << ": distance " << to_x << " m from the first point, " << to_y
                          << " m from the second\n";
            }
            return std::min(to_x, to_y);
        }
    };
}  // namespace
// ---- (end of the task) ----

int main()
{
    return runInverseKinematicsExample<Task>("inverse_kinematics_point_pointpair");
}
