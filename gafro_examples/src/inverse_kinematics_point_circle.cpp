// Tutorial 13 (point - circle): inverse kinematics of the Franka Emika Panda, a point of the tool onto a circle.
//
// The tool point is brought onto a circle, a horizontal ring of 10 cm radius: two constraints, the
// residual (height above the circle's plane, in-plane distance from the centre - radius).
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
    using Target = Circle<double>;

    // The tool: a point 5 cm beyond the TCP along the tool z axis, in the end-effector frame. (It lies on
    // the axis of joint 7, which therefore does not move it: q7 keeps its start value.)
    const Eigen::Vector3d tool_offset(0.0, 0.0, 0.05);

    struct Task
    {
        Point<double> tool{ Point<double>(tool_offset) };
        Eigen::Vector3d c, n;  // the centre and the unit normal of the circle
        double radius = 0.1;
        Target target;
        std::string incidence_label = "distance of p from the circle";

        Task(const Robot &robot, const Vector7 &q_reference)
        {
            const Eigen::Vector3d x = robot.getEEMotor(q_reference).apply(tool).getEuclideanPoint();
            const Eigen::Vector3d e1 = Eigen::Vector3d::UnitX(), e2 = Eigen::Vector3d::UnitY();
            n = Eigen::Vector3d::UnitZ();
            c = x - radius * e1;
            // Three points of the ring: x itself and two points a quarter turn away.
            target = Circle<double>(Point<double>(x), Point<double>(Eigen::Vector3d(c + radius * e2)), Point<double>(Eigen::Vector3d(c - radius * e2)));
        }

        void print() const
        {
            std::cout << "tool point in the EE frame: " << tool << "\n";
            std::cout << "target circle: centre " << str(c) << ", radius " << radius << ", normal " << str(n) << ": " << target << "\n";
        }

        void checkTarget(ErrorLog &log) const
        {
            const Eigen::Vector3d normal = target.getPlane().getNormal();
            log.add("target circle's centre", maxAbsDiff(target.getCenter(), c));
            log.add("target circle's radius", std::abs(target.getRadius() - radius));
            log.add("target circle's plane normal (up to sign)", std::min((normal - n).norm(), (normal + n).norm()));
        }

        /// The distance of the moved tool point p from the circle: from its height h above the plane and its
        /// in-plane distance rho from the centre, sqrt(h^2 + (rho - r)^2).
        double incidenceError(const Eigen::Isometry3d &ee, bool verbose = false) const
        {
            const Eigen::Vector3d p = ee * tool_offset;
            const double height = n.dot(p - c);
            const double in_plane = (p - c - height * n).norm();
            if (verbose)
            {
                std::cout << "moved tool point p = " << str(p) << ": height above the plane " << height << " m, in-plane distance - radius "
                          << in_plane - radius << " m\n";
            }
            return std::hypot(height, in_plane - radius);
        }
    };
}  // namespace
// ---- (end of the task) ----

int main()
{
    return runInverseKinematicsExample<Task>("inverse_kinematics_point_circle");
}
