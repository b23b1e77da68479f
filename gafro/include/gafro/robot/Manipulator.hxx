#pragma once

#include <cmath>
#include <gafro/robot/Manipulator.hpp>
#include <gafro/robot/System.hxx>

namespace gafro
{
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
        if (moving != N)
        {
            throw std::invalid_argument("Manipulator<" + std::to_string(N) + ">: the chain from '" + this->getRootLink() + "' to joint '" +
                                        end_effector_joint + "' has " + std::to_string(moving) + " moving joints, expected " + std::to_string(N));
        }
        if (this->getDoF() != N)
        {
            for (const std::string &j : this->getJointNames())
            {
                if (std::find(chain.getMovingJoints().begin(), chain.getMovingJoints().end(), j) == chain.getMovingJoints().end())
                {
                    throw std::invalid_argument("Manipulator: joint '" + j + "' moves but is not on the chain to '" + end_effector_joint + "'");
                }
            }
        }
        const auto &model = this->getModel();
        for (int i = 0; i < N; ++i)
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
        Motor<T> m = chain_.jointMotor(0, q(0));
        for (int k = 1; k <= i; ++k)
        {
            m = m * chain_.jointMotor(k, q(k));
        }
        return m;
    }

    template <class T, int N>
    Motor<T> Manipulator<T, N>::getEEMotor(const Vector &q) const
    {
        Motor<T> m = chain_.jointMotor(0, q(0));
        for (int k = 1; k < N; ++k)
        {
            m = m * chain_.jointMotor(k, q(k));
        }
        return m * ee_offset_;
    }


    template <class T, int N>
    auto Manipulator<T, N>::getEEGeometricJacobian(const Vector &q) const -> GeometricJacobian
    {
        Motor<T> ee;
        return getEEGeometricJacobian(q, ee);
    }

    template <class T, int N>
    auto Manipulator<T, N>::getEEGeometricJacobian(const Vector &q, Motor<T> &end_effector) const -> GeometricJacobian
    {
        // Column i is M_i B_i ~M_i. Written out: a revolute joint's axis a turned by the joint frame's rotation is
        // w = R a, and its screw is (w; p x w) for the frame origin p; a prismatic joint's is (0; R a).
        GeometricJacobian j;
        Motor<T> m;
        for (int i = 0; i < N; ++i)
        {
            m = i == 0 ? chain_.jointMotor(0, q(0)) : Motor<T>(m * chain_.jointMotor(i, q(i)));
            const Vector3 axis = m.getRotor().quaternion() * chain_.bodies[i].axis;
            if (chain_.bodies[i].type == JointType::prismatic)
            {
                j.col(i) << T(0), T(0), T(0), axis;
            }
            else
            {
                const Vector3 moment = m.getTranslation().cross(axis);
                j.col(i) << axis.z(), -axis.y(), axis.x(), moment;
            }
        }
        end_effector = Motor<T>(m * ee_offset_);
        return j;
    }

    template <class T, int N>
    auto Manipulator<T, N>::getEEAnalyticJacobian(const Vector &q) const -> AnalyticJacobian
    {
        const GeometricJacobian g = getEEGeometricJacobian(q);
        const Motor<T> ee = getEEMotor(q);
        AnalyticJacobian j;
        for (int i = 0; i < N; ++i)
        {
            const typename Motor<T>::Generator screw(Eigen::Matrix<T, 6, 1>(T(-0.5) * g.col(i)));
            j.col(i) = Motor<T>(screw * ee).vector();
        }
        return j;
    }

    template <class T, int N>
    auto Manipulator<T, N>::getEEFrameJacobian(const Vector &q) const -> GeometricJacobian
    {
        // ~M L M written out: the body twist of a spatial twist (w; v at the base origin) is
        // (R^T w; R^T (v + w x p)) for the end-effector rotation R and position p.
        Motor<T> ee;
        return getEEFrameJacobian(q, ee);
    }

    template <class T, int N>
    auto Manipulator<T, N>::getEEFrameJacobian(const Vector &q, Motor<T> &ee) const -> GeometricJacobian
    {
        const GeometricJacobian g = getEEGeometricJacobian(q, ee);
        const Eigen::Matrix<T, 3, 3> rt = ee.getRotor().toRotationMatrix().transpose();
        const Vector3 p = ee.getTranslation();
        GeometricJacobian j;
        for (int i = 0; i < N; ++i)
        {
            const Vector3 w(g(2, i), -g(1, i), g(0, i));
            const Vector3 v = g.col(i).template tail<3>();
            const Vector3 wb = rt * w;
            j.col(i) << wb.z(), -wb.y(), wb.x(), rt * (v + w.cross(p));
        }
        return j;
    }

    template <class T, int N>
    Eigen::Matrix<T, 6, N> Manipulator<T, N>::getEEWorldAlignedJacobian(const Vector &q) const
    {
        const GeometricJacobian g = getEEGeometricJacobian(q);
        const Vector3 p = getEEMotor(q).getTranslation();
        Eigen::Matrix<T, 6, N> j;
        for (int i = 0; i < N; ++i)
        {
            const Vector3 w(g(2, i), -g(1, i), g(0, i));
            const Vector3 v0 = g.col(i).template tail<3>();  // velocity of the point at the base origin
            j.col(i).template head<3>() = v0 + w.cross(p);
            j.col(i).template tail<3>() = w;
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
        Vector q;
        for (int i = 0; i < N; ++i)
        {
            const double lo = isfinite(valueOf(lower_(i))) ? double(valueOf(lower_(i))) : -M_PI;
            const double hi = isfinite(valueOf(upper_(i))) ? double(valueOf(upper_(i))) : M_PI;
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
        forces[N - 1] = wrench.expressedIn(ee_offset_.inverse()).toEigen();
        return forces;
    }

    template <class T, int N>
    auto Manipulator<T, N>::computeJointTorques(const Vector &q, const Vector &dq, const Vector &ddq, const Vector3 &gravity,
                                                const Wrench<T> *wrench) const -> Vector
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
    {
        return chain_.massMatrix(q);
    }

    template <class T, int N>
    const detail::RigidBodyModel<T, N> &Manipulator<T, N>::getChainModel() const
    {
        return chain_;
    }

}  // namespace gafro
