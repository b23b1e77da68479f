// Tutorial 13 (point - sphere): inverse kinematics of the Franka Emika Panda, a point of the tool onto a sphere.
//
// The tool point is brought onto a sphere of 15 cm radius: one constraint, the signed distance |p - c| - r.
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
    using Target = Sphere<double>;

    // The tool: a point 5 cm beyond the TCP along the tool z axis, in the end-effector frame. (It lies on
    // the axis of joint 7, which therefore does not move it: q7 keeps its start value.)
    const Eigen::Vector3d tool_offset(0.0, 0.0, 0.05);

    struct Task
    {
        Point<double> tool{ Point<double>(tool_offset) };
        Eigen::Vector3d c;  // the centre of the sphere
        double radius = 0.15;
        Target target;
        std::string incidence_label = "| |p - c| - r |";

        Task(const Robot &robot, const Vector7 &q_reference)
        {
            const Eigen::Vector3d x = robot.getEEMotor(q_reference).apply(tool).getEuclideanPoint();
            c = x + radius * Eigen::Vector3d(1.0, -1.0, 1.0).normalized();
            target = Sphere<double>(Point<double>(c), radius);
        }

        void print() const
        {
            std::cout << "tool point in the EE frame: " << tool << "\n";
            std::cout << "target sphere: centre " << str(c) << ", radius " << radius << ": " << target << "\n";
        }

        void checkTarget(ErrorLog &log) const
        {
            log.add("target sphere's centre", maxAbsDiff(target.getCenter(), c));
            log.add("target sphere's radius", std::abs(target.getRadius() - radius));
        }

        /// The distance of the moved tool point p from the sphere.
        double incidenceError(const Eigen::Isometry3d &ee, bool verbose = false) const
        {
            const Eigen::Vector3d p = ee * tool_offset;
            const double distance = (p - c).norm() - radius;
            if (verbose)
            {
                std::cout << "moved tool point p = " << str(p) << ": |p - c| - r = " << distance << " m\n";
            }
            return std::abs(distance);
        }
    };
}  // namespace
// ---- (end of the task) ----

int main()
{
    return runInverseKinematicsExample<Task>("inverse_kinematics_point_sphere");
}
