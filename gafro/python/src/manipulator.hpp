// Manipulators behind one interface: gafro.Manipulator is gafro::Manipulator<double, Eigen::Dynamic> (any number of
// joints, decided by the chain), gafro.UR5 and gafro.FrankaEmikaRobot the fixed sizes 6 and 7. They are compiled in
// translation units apart from the bindings (manipulator_*.cpp for the kinematics and dynamics,
// inverse_kinematics_*.cpp for the solver), so that they build in parallel with them.
//
// Joint vectors cross this interface as pointers to N doubles, batches as n x N row-major arrays; results are
// written row-major. The batch functions loop in C++ and touch no Python object (they run without the GIL).
#pragma once

#include <gafro/optimization.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <variant>

// System<double> and the robot-file loaders are compiled once (in manipulator_dof_1_2_3.cpp), not in every unit that
// uses them.
extern template class gafro::System<double>;
extern template gafro::System<double> gafro::loadSystem<double>(const std::string &, const gafro::RobotFileOptions &);
extern template gafro::System<double> gafro::loadSystemFromString<double>(const std::string &, const std::string &, const gafro::RobotFileOptions &);

namespace gafro_python
{
    /// The largest number of moving joints a Python Manipulator can have.
    using InverseKinematicsOptions = gafro::InverseKinematicsOptions<double>;

    /// gafro::InverseKinematicsResult with a run-time joint vector.
    struct InverseKinematicsSolution
    {
        gafro::InverseKinematicsStatus status = gafro::InverseKinematicsStatus::invalid_input;
        Eigen::VectorXd q;
        int iterations = 0;
        double residual = 0;
        int restarts = 0;

        [[nodiscard]] bool converged() const
        {
            return status == gafro::InverseKinematicsStatus::converged;
        }
    };

    /// The results of a batch of solves, one row or entry per problem.
    struct InverseKinematicsBatch
    {
        std::vector<int> status;
        Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> q;
        std::vector<int> iterations;
        std::vector<double> residual;
        std::vector<int> restarts;
    };

    /// The tool primitives (in the end-effector frame) and target primitives of SingleManipulatorTarget.
    using ToolPrimitive = std::variant<gafro::Point<double>, gafro::Line<double>, gafro::Plane<double>>;
    using TargetPrimitive = std::variant<gafro::Point<double>, gafro::Line<double>, gafro::PointPair<double>, gafro::Circle<double>,
                                         gafro::Plane<double>, gafro::Sphere<double>>;

    /// The residual size of a tool/target pair, 0 when SingleManipulatorTarget has no residual for it.
    int targetResidualSize(const ToolPrimitive &tool, const TargetPrimitive &target);
    /// The primitives' class names, for messages: "Point", "Line", "Plane"; "Point" to "Sphere".
    const char *toolName(const ToolPrimitive &tool);
    const char *targetName(const TargetPrimitive &target);

    class AnyManipulator
    {
      public:
        virtual ~AnyManipulator() = default;

        [[nodiscard]] virtual int dof() const = 0;
        [[nodiscard]] virtual const gafro::System<double> &system() const = 0;
        [[nodiscard]] virtual const std::string &endEffectorJoint() const = 0;
        [[nodiscard]] virtual const double *limitsMin() const = 0;
        [[nodiscard]] virtual const double *limitsMax() const = 0;

        [[nodiscard]] virtual gafro::Motor<double> eeMotor(const double *q) const = 0;
        [[nodiscard]] virtual gafro::Motor<double> jointMotor(int i, const double *q) const = 0;
        /// 6 x N.
        virtual void jacobian(const double *q, gafro::ReferenceFrame frame, double *out) const = 0;
        /// 8 x N.
        virtual void analyticJacobian(const double *q, double *out) const = 0;
        virtual void torques(const double *q, const double *dq, const double *ddq, const Eigen::Vector3d &gravity,
                             const gafro::Wrench<double> *end_effector_wrench, double *out) const = 0;
        virtual void accelerations(const double *q, const double *dq, const double *tau, const Eigen::Vector3d &gravity,
                                   const gafro::Wrench<double> *end_effector_wrench, double *out) const = 0;
        /// N x N.
        virtual void massMatrix(const double *q, double *out) const = 0;
        /// The torques (N) and their derivatives d tau / dq and d tau / d(dq) (N x N each).
        virtual void torquesDerivatives(const double *q, const double *dq, const double *ddq, const Eigen::Vector3d &gravity,
                                        const gafro::Wrench<double> *end_effector_wrench, double *tau, double *dtau_dq, double *dtau_dv) const = 0;
        /// The accelerations (N) and their derivatives d ddq / dq, d ddq / d(dq) and d ddq / d tau (N x N each).
        virtual void accelerationsDerivatives(const double *q, const double *dq, const double *tau, const Eigen::Vector3d &gravity,
                                              const gafro::Wrench<double> *end_effector_wrench, double *ddq, double *dddq_dq, double *dddq_dv,
                                              double *dddq_dtau) const = 0;
        /// M(q)^-1, N x N.
        virtual void massMatrixInverse(const double *q, double *out) const = 0;
        virtual void randomConfiguration(std::uint64_t seed, double *out) const = 0;
        /// n configurations from one generator seeded with `seed`.
        virtual void randomConfigurations(std::uint64_t seed, Eigen::Index n, double *out) const = 0;

        // Batches of n samples.
        /// n x 4 x 4.
        virtual void eeMotors(const double *q, Eigen::Index n, double *out) const = 0;
        /// n x 8: the motor coefficients.
        virtual void eeMotorCoefficients(const double *q, Eigen::Index n, double *out) const = 0;
        /// n x 6 x N.
        virtual void jacobians(const double *q, Eigen::Index n, gafro::ReferenceFrame frame, double *out) const = 0;
        /// n x 8 x N.
        virtual void analyticJacobians(const double *q, Eigen::Index n, double *out) const = 0;
        virtual void torquesBatch(const double *q, const double *dq, const double *ddq, Eigen::Index n, const Eigen::Vector3d &gravity,
                                  double *out) const = 0;
        virtual void accelerationsBatch(const double *q, const double *dq, const double *tau, Eigen::Index n, const Eigen::Vector3d &gravity,
                                        double *out) const = 0;
        /// n x N x N.
        virtual void massMatrices(const double *q, Eigen::Index n, double *out) const = 0;

        // Inverse kinematics (defined in inverse_kinematics_dof_*.cpp).
        [[nodiscard]] virtual InverseKinematicsSolution solvePose(const gafro::Motor<double> &target, const double *q0,
                                                                  const InverseKinematicsOptions &options) const = 0;
        [[nodiscard]] virtual InverseKinematicsSolution solvePrimitive(const ToolPrimitive &tool, const TargetPrimitive &target, const double *q0,
                                                                       const InverseKinematicsOptions &options) const = 0;
        /// The residual of the pair at q and, when `jacobian` is given, its Jacobian (residual size x N).
        virtual void primitiveError(const ToolPrimitive &tool, const TargetPrimitive &target, const double *q, Eigen::VectorXd &error,
                                    Eigen::MatrixXd *jacobian) const = 0;
        /// n pose problems; q0 holds n starts, or one start for all when `shared_start`.
        [[nodiscard]] virtual InverseKinematicsBatch solvePoseBatch(const std::vector<gafro::Motor<double>> &targets, const double *q0,
                                                                    bool shared_start, const InverseKinematicsOptions &options) const = 0;
    };

    template <int N>
    class ManipulatorImpl final : public AnyManipulator
    {
      public:
        using Vector = Eigen::Matrix<double, N, 1>;

        explicit ManipulatorImpl(gafro::Manipulator<double, N> manipulator);

        [[nodiscard]] int dof() const override;
        [[nodiscard]] const gafro::System<double> &system() const override;
        [[nodiscard]] const std::string &endEffectorJoint() const override;
        [[nodiscard]] const double *limitsMin() const override;
        [[nodiscard]] const double *limitsMax() const override;

        [[nodiscard]] gafro::Motor<double> eeMotor(const double *q) const override;
        [[nodiscard]] gafro::Motor<double> jointMotor(int i, const double *q) const override;
        void jacobian(const double *q, gafro::ReferenceFrame frame, double *out) const override;
        void analyticJacobian(const double *q, double *out) const override;
        void torques(const double *q, const double *dq, const double *ddq, const Eigen::Vector3d &gravity,
                     const gafro::Wrench<double> *end_effector_wrench, double *out) const override;
        void accelerations(const double *q, const double *dq, const double *tau, const Eigen::Vector3d &gravity,
                           const gafro::Wrench<double> *end_effector_wrench, double *out) const override;
        void massMatrix(const double *q, double *out) const override;
        void torquesDerivatives(const double *q, const double *dq, const double *ddq, const Eigen::Vector3d &gravity,
                                const gafro::Wrench<double> *end_effector_wrench, double *tau, double *dtau_dq, double *dtau_dv) const override;
        void accelerationsDerivatives(const double *q, const double *dq, const double *tau, const Eigen::Vector3d &gravity,
                                      const gafro::Wrench<double> *end_effector_wrench, double *ddq, double *dddq_dq, double *dddq_dv,
                                      double *dddq_dtau) const override;
        void massMatrixInverse(const double *q, double *out) const override;
        void randomConfiguration(std::uint64_t seed, double *out) const override;
        void randomConfigurations(std::uint64_t seed, Eigen::Index n, double *out) const override;

        void eeMotors(const double *q, Eigen::Index n, double *out) const override;
        void eeMotorCoefficients(const double *q, Eigen::Index n, double *out) const override;
        void jacobians(const double *q, Eigen::Index n, gafro::ReferenceFrame frame, double *out) const override;
        void analyticJacobians(const double *q, Eigen::Index n, double *out) const override;
        void torquesBatch(const double *q, const double *dq, const double *ddq, Eigen::Index n, const Eigen::Vector3d &gravity,
                          double *out) const override;
        void accelerationsBatch(const double *q, const double *dq, const double *tau, Eigen::Index n, const Eigen::Vector3d &gravity,
                                double *out) const override;
        void massMatrices(const double *q, Eigen::Index n, double *out) const override;

        [[nodiscard]] InverseKinematicsSolution solvePose(const gafro::Motor<double> &target, const double *q0,
                                                          const InverseKinematicsOptions &options) const override;
        [[nodiscard]] InverseKinematicsSolution solvePrimitive(const ToolPrimitive &tool, const TargetPrimitive &target, const double *q0,
                                                               const InverseKinematicsOptions &options) const override;
        void primitiveError(const ToolPrimitive &tool, const TargetPrimitive &target, const double *q, Eigen::VectorXd &error,
                            Eigen::MatrixXd *jacobian) const override;
        [[nodiscard]] InverseKinematicsBatch solvePoseBatch(const std::vector<gafro::Motor<double>> &targets, const double *q0, bool shared_start,
                                                            const InverseKinematicsOptions &options) const override;

        /// The C++ manipulator, for the computations compiled apart from this interface (the optimal control).
        [[nodiscard]] const gafro::Manipulator<double, N> &model() const
        {
            return manipulator_;
        }

      private:
        gafro::Manipulator<double, N> manipulator_;
    };

    /// The manipulator of N joints (or Eigen::Dynamic) on `system` up to `end_effector_joint` (manipulator_*.cpp).
    template <int N>
    std::unique_ptr<AnyManipulator> makeManipulatorOf(gafro::System<double> system, const std::string &end_effector_joint);

    /// The manipulator on the chain to `end_effector_joint`, of the size of that chain: a ValueError when it has no
    /// moving joint, or when the system has moving joints off the chain.
    std::unique_ptr<AnyManipulator> makeManipulator(gafro::System<double> system, const std::string &end_effector_joint);

    /// The object of the Python class Manipulator (and of its subclasses FrankaEmikaRobot and UR5); targets of
    /// inverse kinematics share the manipulator they were made for.
    struct PyManipulator
    {
        std::shared_ptr<const AnyManipulator> impl;
    };

    /// The object of the Python class SingleManipulatorTarget: the manipulator it was made for, a tool primitive and a
    /// target primitive (a pair with a residual). Inverse kinematics and optimal control take it as their task.
    struct PyTarget
    {
        std::shared_ptr<const AnyManipulator> manipulator;
        ToolPrimitive tool;
        TargetPrimitive target;
    };

    /// The shipped robots, as their C++ classes build them.
    std::unique_ptr<AnyManipulator> makeFrankaEmikaRobot(const std::string &end_effector_joint);
    std::unique_ptr<AnyManipulator> makeUR5(const std::string &end_effector_joint);

}  // namespace gafro_python
