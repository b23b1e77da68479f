#pragma once

#include <algorithm>
#include <cmath>
#include <gafro/algebra/cga/Motor.hxx>
#include <gafro/robot/Manipulator.hpp>
#include <gafro/robot/System.hxx>
#include <gafro/robot/algorithm/RigidBodyDerivatives.hxx>

namespace gafro
{
    namespace detail
    {
        /// R a for the rotation R of a motor and a joint axis a. A coordinate axis e_k (the axis_index of the
        /// body) gives column k of R, read off the rotor's quaternion (w, x, y, z) = (s, -e23, e13, -e12) in a
        /// third of the arithmetic of a rotation.
        template <class T>
        GAFRO_ALWAYS_INLINE Eigen::Matrix<T, 3, 1> rotateAxis(const Motor<T> &m, const Body<T> &body)
        {
            const auto &v = m.vector();
            const T w = v(0), x = -v(3), y = v(2), z = -v(1);
            switch (body.axis_index)
            {
                case 0:
                    return { T(1) - T(2) * (y * y + z * z), T(2) * (x * y + w * z), T(2) * (x * z - w * y) };
                case 1:
                    return { T(2) * (x * y - w * z), T(1) - T(2) * (x * x + z * z), T(2) * (y * z + w * x) };
                case 2:
                    return { T(2) * (x * z + w * y), T(2) * (y * z - w * x), T(1) - T(2) * (x * x + y * y) };
                default:
                    return m.getRotor().quaternion() * body.axis;
            }
        }
    }  // namespace detail

    template <class T>
    System<T> holdingJointsOffChain(const System<T> &system, const std::string &end_effector_joint, std::vector<std::pair<std::string, T>> *held)
    {
        System<T> copy = system;
        if (!copy.isFinalized())
        {
            copy.finalize();
        }
        copy.addKinematicChain(end_effector_joint, end_effector_joint);
        const std::vector<std::string> &chain = copy.getKinematicChain(end_effector_joint).getMovingJoints();
        const auto onChain = [&chain](const std::string &name) { return std::find(chain.begin(), chain.end(), name) != chain.end(); };
        typename System<T>::Vector q = System<T>::Vector::Zero(copy.getDoF());
        for (int i = 0; i < copy.getDoF(); ++i)
        {
            const Joint<T> &j = copy.getJoint(copy.getJointNames()[static_cast<std::size_t>(i)]);
            if (!onChain(j.getName()))
            {
                using std::clamp;
                q(i) = clamp(T(0), j.getLimits().lower, j.getLimits().upper);
            }
        }
        // Every moving joint off the chain is fixed, followers included (also those of a fixed joint, which move
        // with nothing).
        std::vector<std::string> off;
        const typename System<T>::Vector all = copy.getMovingJointPositions(q);
        const typename System<T>::Matrix g = copy.getCouplingMatrix();
        const std::vector<std::string> &moving = copy.getMovingJointNames();
        for (std::size_t k = 0; k < moving.size(); ++k)
        {
            if (onChain(moving[k]))
            {
                continue;
            }
            for (int i = 0; i < copy.getDoF(); ++i)
            {
                const std::string &master = copy.getJointNames()[static_cast<std::size_t>(i)];
                if (valueOf(g(static_cast<Eigen::Index>(k), i)) != 0 && onChain(master))
                {
                    throw std::invalid_argument("joint '" + moving[k] + "' is off the chain to '" + end_effector_joint + "' but follows joint '" + master +
                                                "' on it: a follower moved by the chain cannot be held fixed");
                }
            }
            off.push_back(moving[k]);
            if (held != nullptr)
            {
                held->emplace_back(moving[k], all(static_cast<Eigen::Index>(k)));
            }
        }
        return off.empty() ? copy : copy.withJointsFixed(off, q);
    }

    template <class T, int N>
    Manipulator<T, N>::Manipulator(System<T> system, const std::string &end_effector_joint)
      : System<T>(std::move(system)), ee_joint_(end_effector_joint)
    {
        if (!this->isFinalized())
        {
            this->finalize();
        }
        this->addKinematicChain(end_effector_joint, end_effector_joint);
        const KinematicChain<T> &chain = this->getKinematicChain(end_effector_joint);
        const int moving = static_cast<int>(chain.getMovingJoints().size());
        if constexpr (N == Eigen::Dynamic)
        {
            if (moving < 1)
            {
                throw std::invalid_argument("Manipulator: the chain from '" + this->getRootLink() + "' to joint '" + end_effector_joint +
                                            "' has 0 moving joints, expected at least 1");
            }
            chain_.bodies.resize(static_cast<std::size_t>(moving));
            lower_.resize(moving);
            upper_.resize(moving);
        }
        else if (moving != N)
        {
            throw std::invalid_argument("Manipulator<" + std::to_string(N) + ">: the chain from '" + this->getRootLink() + "' to joint '" +
                                        end_effector_joint + "' has " + std::to_string(moving) + " moving joints, expected " + std::to_string(N));
        }
        // Every moving joint on the chain (gafro::holdingJointsOffChain fixes the others), and none a follower.
        for (const std::string &j : this->getMovingJointNames())
        {
            if (std::find(chain.getMovingJoints().begin(), chain.getMovingJoints().end(), j) == chain.getMovingJoints().end())
            {
                throw std::invalid_argument("Manipulator: joint '" + j + "' moves but is not on the chain to '" + end_effector_joint + "'");
            }
            if (this->getJoint(j).isFollower())
            {
                throw std::invalid_argument("Manipulator: joint '" + j + "' follows joint '" + this->getJoint(j).getMimic()->joint +
                                            "' (a mimic joint); a manipulator's chain has independent joints only (use System for coupled chains)");
            }
        }
        const auto &model = this->getModel();
        chain_.singular_pivot = model.singular_pivot;
        for (int i = 0; i < moving; ++i)
        {
            chain_.bodies[i] = model.bodies[i];
            lower_(i) = this->getJoint(this->getJointNames()[i]).getLimits().lower;
            upper_(i) = this->getJoint(this->getJointNames()[i]).getLimits().upper;
        }
        const std::string &ee_link = this->getJoint(end_effector_joint).getChildLink();
        ee_offset_ = this->getLinkPlacement(ee_link).second;
    }

    template <class T, int N>
    const std::string &Manipulator<T, N>::getEEJoint() const
    {
        return ee_joint_;
    }

    template <class T, int N>
    Motor<T> Manipulator<T, N>::getJointMotor(int i, const Vector &q) const
    {
        checkChainSize(q, "Manipulator::getJointMotor");
        if (i < 0 || i >= dof())
        {
            throw std::out_of_range("Manipulator::getJointMotor: joint index " + std::to_string(i) + " is not in [0, " + std::to_string(dof()) +
                                    ")");
        }
        return chain_.bodyMotors(q)[i];
    }

    template <class T, int N>
    void Manipulator<T, N>::checkChainSize(const Vector &q, const char *what) const
    {
        if constexpr (N == Eigen::Dynamic)
        {
            if (q.size() != dof())
            {
                throw std::invalid_argument(std::string(what) + ": q has size " + std::to_string(q.size()) + ", expected " + std::to_string(dof()) +
                                            " (the joints of the chain to '" + ee_joint_ + "')");
            }
        }
    }

    template <class T, int N>
    Motor<T> Manipulator<T, N>::getEEMotor(const Vector &q) const
    {
        checkChainSize(q, "Manipulator::getEEMotor");
        return chain_.bodyMotors(q)[dof() - 1] * ee_offset_;
    }

    template <class T, int N>
    auto Manipulator<T, N>::getJacobian(const Vector &q, ReferenceFrame frame, Motor<T> *end_effector) const -> GeometricJacobian
    {
        checkChainSize(q, "Manipulator::getJacobian");
        if (frame == ReferenceFrame::local)
        {
            return bodyJacobian(q, end_effector);
        }
        // Column i is M_i B_i ~M_i. Written out: a revolute joint's axis a turned by the joint frame's rotation is
        // w = R a, and its screw is (w; p x w) for the frame origin p; a prismatic joint's is (0; R a).
        GeometricJacobian j(6, dof());
        const auto frames = chain_.bodyMotors(q);
        for (int i = 0; i < dof(); ++i)
        {
            const Vector3 axis = detail::rotateAxis(frames[i], chain_.bodies[i]);
            if (chain_.bodies[i].type == JointType::prismatic)
            {
                j.col(i) = ScrewLayout<T>::coefficients(Vector3::Zero(), axis);
            }
            else
            {
                j.col(i) = ScrewLayout<T>::coefficients(axis, frames[i].getTranslation().cross(axis));
            }
        }
        const Motor<T> ee = frames[dof() - 1] * ee_offset_;
        if (frame == ReferenceFrame::local_world_aligned)
        {
            // The velocity of the end-effector origin p is that of the point at the root origin plus w x p.
            const Vector3 p = ee.getTranslation();
            for (int i = 0; i < dof(); ++i)
            {
                j.col(i).template tail<3>() += ScrewLayout<T>::angular(j.col(i)).cross(p);
            }
        }
        if (end_effector)
        {
            *end_effector = ee;
        }
        return j;
    }

    template <class T, int N>
    auto Manipulator<T, N>::getEEGeometricJacobian(const Vector &q) const -> GeometricJacobian
    {
        return getJacobian(q, ReferenceFrame::world);
    }

    template <class T, int N>
    auto Manipulator<T, N>::getEEFrameJacobian(const Vector &q) const -> GeometricJacobian
    {
        return getJacobian(q, ReferenceFrame::local);
    }

    template <class T, int N>
    auto Manipulator<T, N>::getEEAnalyticJacobian(const Vector &q) const -> AnalyticJacobian
    {
        Motor<T> ee;
        const GeometricJacobian g = getJacobian(q, ReferenceFrame::world, &ee);
        AnalyticJacobian j(8, dof());
        for (int i = 0; i < dof(); ++i)
        {
            const typename Motor<T>::Generator screw(Eigen::Matrix<T, 6, 1>(T(-0.5) * g.col(i)));
            j.col(i) = Motor<T>(screw * ee).vector();
        }
        return j;
    }

    template <class T, int N>
    auto Manipulator<T, N>::bodyJacobian(const Vector &q, Motor<T> *end_effector) const -> GeometricJacobian
    {
        // One pass from the end effector to the base. E_i = J_{i+1} ... J_{N-1} O, the motor of the end effector
        // in the frame of joint i (O the end-effector offset), maps end-effector coordinates x to R x + p in that
        // frame. Joint i's unit screw, the axis a through the frame's origin, is in end-effector coordinates the
        // direction w = R^T a through the point -R^T p: its body twist is (w; R^T (a x p)). The rotations by R^T
        // are written out with the conjugate of the rotor's quaternion (vector part (e23, -e13, e12)), and the
        // last product J_0 E_0 is the end-effector motor: no forward pass is needed.
        GeometricJacobian j(6, dof());
        const auto joints = chain_.jointMotors(q);
        Motor<T> e = ee_offset_;
        for (int i = dof() - 1; i >= 0; --i)
        {
            const auto &m = e.vector();
            T px, py, pz;
            detail::motorTranslation(m.data(), px, py, pz);
            const T s = m(0), qx = m(3), qy = -m(2), qz = m(1);  // R^T: the conjugate quaternion's vector part
            // x -> x + 2 s (q x x) + 2 q x (q x x)
            const auto rotate = [&](const T &x, const T &y, const T &z) {
                const T cx = T(2) * (qy * z - qz * y), cy = T(2) * (qz * x - qx * z), cz = T(2) * (qx * y - qy * x);
                return Vector3(x + s * cx + (qy * cz - qz * cy), y + s * cy + (qz * cx - qx * cz), z + s * cz + (qx * cy - qy * cx));
            };
            const Vector3 &a = chain_.bodies[i].axis;
            const Vector3 w = rotate(a.x(), a.y(), a.z());
            if (chain_.bodies[i].type == JointType::prismatic)
            {
                j.col(i) = ScrewLayout<T>::coefficients(Vector3::Zero(), w);
            }
            else
            {
                j.col(i) = ScrewLayout<T>::coefficients(w, rotate(a.y() * pz - a.z() * py, a.z() * px - a.x() * pz, a.x() * py - a.y() * px));
            }
            e = joints[i] * e;
        }
        if (end_effector)
        {
            *end_effector = e;
        }
        return j;
    }

    template <class T, int N>
    auto Manipulator<T, N>::getJointLimitsMin() const -> const Vector &
    {
        return lower_;
    }

    template <class T, int N>
    auto Manipulator<T, N>::getJointLimitsMax() const -> const Vector &
    {
        return upper_;
    }

    template <class T, int N>
    template <class Generator>
        requires std::uniform_random_bit_generator<std::remove_cvref_t<Generator>>
    auto Manipulator<T, N>::getRandomConfiguration(Generator &generator) const -> Vector
    {
        using std::isfinite;
        Vector q(dof());
        for (int i = 0; i < dof(); ++i)
        {
            // An infinite side is replaced by a turn from the finite one (or by -pi, pi when both are infinite).
            const bool finite_lower = isfinite(valueOf(lower_(i))), finite_upper = isfinite(valueOf(upper_(i)));
            const double lo = finite_lower ? double(valueOf(lower_(i))) : (finite_upper ? double(valueOf(upper_(i))) - 2 * M_PI : -M_PI);
            const double hi = finite_upper ? double(valueOf(upper_(i))) : (finite_lower ? double(valueOf(lower_(i))) + 2 * M_PI : M_PI);
            q(i) = T(std::uniform_real_distribution<double>(lo, hi)(generator));
        }
        return q;
    }

    template <class T, int N>
    auto Manipulator<T, N>::getRandomConfiguration(std::uint64_t seed) const -> Vector
    {
        std::mt19937_64 generator(seed);
        return getRandomConfiguration(generator);
    }

    template <class T, int N>
    detail::BodyArray<detail::Vector6<T>, N> Manipulator<T, N>::endEffectorForces(const Wrench<T> &wrench) const
    {
        auto forces = chain_.makeForces();
        forces[dof() - 1] = wrench.expressedIn(ee_offset_.reverse()).toEigen();
        return forces;
    }

    template <class T, int N>
    auto Manipulator<T, N>::computeJointTorques(const Vector &q, const Vector &dq, const Vector &ddq, const Vector3 &gravity,
                                                const Wrench<T> *wrench) const -> Vector
        requires(N != Eigen::Dynamic)
    {
        if (!wrench)
        {
            return chain_.inverseDynamics(q, dq, ddq, gravity, nullptr);
        }
        const auto forces = endEffectorForces(*wrench);
        return chain_.inverseDynamics(q, dq, ddq, gravity, &forces);
    }

    template <class T, int N>
    auto Manipulator<T, N>::computeJointAccelerations(const Vector &q, const Vector &dq, const Vector &tau, const Vector3 &gravity,
                                                      const Wrench<T> *wrench) const -> Vector
        requires(N != Eigen::Dynamic)
    {
        if (!wrench)
        {
            return chain_.forwardDynamics(q, dq, tau, gravity, nullptr);
        }
        const auto forces = endEffectorForces(*wrench);
        return chain_.forwardDynamics(q, dq, tau, gravity, &forces);
    }

    template <class T, int N>
    auto Manipulator<T, N>::getMassMatrix(const Vector &q) const -> Matrix
        requires(N != Eigen::Dynamic)
    {
        return chain_.massMatrix(q);
    }

    template <class T, int N>
    auto Manipulator<T, N>::computeJointTorquesDerivatives(const Vector &q, const Vector &dq, const Vector &ddq, const Vector3 &gravity,
                                                           const Wrench<T> *wrench) const -> JointTorquesDerivatives<T, N>
        requires(N != Eigen::Dynamic)
    {
        JointTorquesDerivatives<T, N> out;
        if (!wrench)
        {
            out.tau = detail::inverseDynamicsDerivatives(chain_, q, dq, ddq, gravity, nullptr, out.dq, out.dv);
            return out;
        }
        const auto forces = endEffectorForces(*wrench);
        out.tau = detail::inverseDynamicsDerivatives(chain_, q, dq, ddq, gravity, &forces, out.dq, out.dv);
        return out;
    }

    template <class T, int N>
    auto Manipulator<T, N>::computeJointAccelerationsDerivatives(const Vector &q, const Vector &dq, const Vector &tau, const Vector3 &gravity,
                                                                 const Wrench<T> *wrench) const -> JointAccelerationsDerivatives<T, N>
        requires(N != Eigen::Dynamic)
    {
        JointAccelerationsDerivatives<T, N> out;
        if (!wrench)
        {
            detail::forwardDynamicsDerivatives(chain_, q, dq, tau, gravity, nullptr, out.ddq, out.dq, out.dv, out.dtau);
            return out;
        }
        const auto forces = endEffectorForces(*wrench);
        detail::forwardDynamicsDerivatives(chain_, q, dq, tau, gravity, &forces, out.ddq, out.dq, out.dv, out.dtau);
        return out;
    }

    template <class T, int N>
    auto Manipulator<T, N>::computeJointAccelerationsAndGravity(const Vector &q, const Vector &dq, const Vector &tau, const Vector3 &gravity,
                                                                Vector &gravity_torques) const -> Vector requires(N != Eigen::Dynamic)
    {
        return detail::forwardDynamicsAndGravity(chain_, q, dq, tau, gravity, nullptr, gravity_torques);
    }

    template <class T, int N>
    auto Manipulator<T, N>::computeJointAccelerationsDerivativesAndGravity(const Vector &q, const Vector &dq, const Vector &tau,
                                                                           const Vector3 &gravity,
                                                                           JointTorquesDerivatives<T, N> &gravity_torques) const
      -> JointAccelerationsDerivatives<T, N>
        requires(N != Eigen::Dynamic)
    {
        JointAccelerationsDerivatives<T, N> out;
        detail::GravityTorquesDerivatives<T, N> resting;
        detail::forwardDynamicsDerivatives(chain_, q, dq, tau, gravity, nullptr, out.ddq, out.dq, out.dv, out.dtau, &resting);
        gravity_torques.tau = resting.tau;
        gravity_torques.dq = resting.dq;
        gravity_torques.dv.setZero();  // C(q, dq) dq is quadratic in dq: no first-order change at rest
        return out;
    }

    template <class T, int N>
    auto Manipulator<T, N>::computeMinverse(const Vector &q) const -> Matrix requires(N != Eigen::Dynamic)
    {
        return detail::inverseMassMatrix(chain_, q);
    }

}  // namespace gafro
