#include "robot_benchmark_peers.hpp"

#include <benchmark/benchmark.h>
#include <filesystem>
#include <fstream>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <memory>
#include <mujoco/mujoco.h>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace peers
{
    namespace
    {
        constexpr int count = 64;
        std::string urdf_file;
        Samples stored;

        const std::string &urdf_path()
        {
            return urdf_file;
        }

        const Samples &samples()
        {
            return stored;
        }

    // ---------------------------------------------------------------------------------------------
    // KDL: the chain from the URDF, with the fingers' inertias added to the hand (held closed, as gafro holds them).
    struct Kdl
    {
        KDL::Chain chain;
        std::unique_ptr<KDL::ChainFkSolverPos_recursive> fk;
        std::unique_ptr<KDL::ChainJntToJacSolver> jacobian;
        std::unique_ptr<KDL::ChainIdSolver_RNE> id;
        std::unique_ptr<KDL::ChainFdSolver_RNE> fd;
        std::unique_ptr<KDL::ChainDynParam> dynamics;

        Kdl()
        {
            KDL::Tree tree;
            if (!kdl_parser::treeFromFile(urdf_path(), tree))
            {
                throw std::runtime_error("KDL cannot parse panda.urdf");
            }
            KDL::Chain raw;
            tree.getChain("panda_link0", "panda_hand_tcp", raw);
            for (unsigned k = 0; k < raw.getNrOfSegments(); ++k)
            {
                const KDL::Segment &s = raw.getSegment(k);
                KDL::RigidBodyInertia inertia = s.getInertia();
                for (const auto &child : GetTreeElementChildren(tree.getSegment(s.getName())->second))
                {
                    const KDL::Segment &c = GetTreeElementSegment(child->second);
                    const bool on_chain = k + 1 < raw.getNrOfSegments() && raw.getSegment(k + 1).getName() == c.getName();
                    if (!on_chain)
                    {
                        inertia = inertia + c.pose(0.0) * c.getInertia();  // the fingers, held closed as FrankaEmikaRobot holds them
                    }
                }
                chain.addSegment(KDL::Segment(s.getName(), s.getJoint(), s.getFrameToTip(), inertia));
            }
            const KDL::Vector g(0, 0, -9.81);
            fk = std::make_unique<KDL::ChainFkSolverPos_recursive>(chain);
            jacobian = std::make_unique<KDL::ChainJntToJacSolver>(chain);
            id = std::make_unique<KDL::ChainIdSolver_RNE>(chain, g);
            fd = std::make_unique<KDL::ChainFdSolver_RNE>(chain, g);
            dynamics = std::make_unique<KDL::ChainDynParam>(chain, g);
        }
    };

    Kdl &kdl()
    {
        static Kdl k;
        return k;
    }

    KDL::JntArray toKdl(const Joints &v)
    {
        KDL::JntArray a(7);
        for (int i = 0; i < 7; ++i)
        {
            a(i) = v[i];
        }
        return a;
    }

    // ---------------------------------------------------------------------------------------------
    // MuJoCo: the same URDF without its (unshipped) meshes; fixed joints are fused, as MuJoCo does by default.
    struct Mujoco
    {
        mjModel *model = nullptr;
        mjData *data = nullptr;
        int hand = -1;

        Mujoco()
        {
            std::ifstream in(urdf_path());
            std::stringstream text;
            text << in.rdbuf();
            std::string urdf = std::regex_replace(text.str(), std::regex("<visual>[\\s\\S]*?</visual>|<collision>[\\s\\S]*?</collision>"), "");
            urdf = std::regex_replace(urdf, std::regex("(<robot[^>]*>)"), "$1<mujoco><compiler discardvisual=\"true\" balanceinertia=\"false\"/></mujoco>");
            // The fingers held closed, as FrankaEmikaRobot holds them: the same 7 joints in every model.
            urdf = std::regex_replace(urdf, std::regex("(<joint name=\"panda_finger_joint[12]\" type=)\"prismatic\""), "$1\"fixed\"");
            const std::string path = (std::filesystem::temp_directory_path() / "gafro_benchmark_panda_mujoco.urdf").string();
            std::ofstream(path) << urdf;
            char error[1000] = "";
            model = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
            if (!model)
            {
                throw std::runtime_error(std::string("MuJoCo cannot load the Panda: ") + error);
            }
            data = mj_makeData(model);
            hand = mj_name2id(model, mjOBJ_BODY, "panda_hand");
            if (hand < 0)
            {
                hand = model->nbody - 1;
            }
        }

        ~Mujoco()
        {
            mj_deleteData(data);
            mj_deleteModel(model);
        }

        void set(const Joints &q, const Joints &dq)
        {
            for (int i = 0; i < 7; ++i)
            {
                data->qpos[i] = q[i];
                data->qvel[i] = dq[i];
            }
        }
    };

    Mujoco &mujoco()
    {
        static Mujoco m;
        return m;
    }

    void kdlForwardKinematics(benchmark::State &state)
    {
        const Samples &s = samples();
        std::vector<KDL::JntArray> q;
        for (const auto &x : s.q)
        {
            q.push_back(toKdl(x));
        }
        KDL::Frame f;
        int i = 0;
        for (auto _ : state)
        {
            kdl().fk->JntToCart(q[i], f);
            benchmark::DoNotOptimize(f);
            i = (i + 1) % count;
        }
    }

    void kdlJacobian(benchmark::State &state)
    {
        const Samples &s = samples();
        std::vector<KDL::JntArray> q;
        for (const auto &x : s.q)
        {
            q.push_back(toKdl(x));
        }
        KDL::Jacobian j(7);
        int i = 0;
        for (auto _ : state)
        {
            kdl().jacobian->JntToJac(q[i], j);
            benchmark::DoNotOptimize(j.data.data());
            i = (i + 1) % count;
        }
    }

    void kdlInverseDynamics(benchmark::State &state)
    {
        const Samples &s = samples();
        std::vector<KDL::JntArray> q, dq, ddq;
        for (int k = 0; k < count; ++k)
        {
            q.push_back(toKdl(s.q[k]));
            dq.push_back(toKdl(s.dq[k]));
            ddq.push_back(toKdl(s.ddq[k]));
        }
        KDL::Wrenches none(kdl().chain.getNrOfSegments(), KDL::Wrench::Zero());
        KDL::JntArray tau(7);
        int i = 0;
        for (auto _ : state)
        {
            kdl().id->CartToJnt(q[i], dq[i], ddq[i], none, tau);
            benchmark::DoNotOptimize(tau.data.data());
            i = (i + 1) % count;
        }
    }

    void kdlForwardDynamics(benchmark::State &state)
    {
        const Samples &s = samples();
        std::vector<KDL::JntArray> q, dq, tau;
        for (int k = 0; k < count; ++k)
        {
            q.push_back(toKdl(s.q[k]));
            dq.push_back(toKdl(s.dq[k]));
            tau.push_back(toKdl(s.tau[k]));
        }
        KDL::Wrenches none(kdl().chain.getNrOfSegments(), KDL::Wrench::Zero());
        KDL::JntArray ddq(7);
        int i = 0;
        for (auto _ : state)
        {
            kdl().fd->CartToJnt(q[i], dq[i], tau[i], none, ddq);
            benchmark::DoNotOptimize(ddq.data.data());
            i = (i + 1) % count;
        }
    }

    void kdlMassMatrix(benchmark::State &state)
    {
        const Samples &s = samples();
        std::vector<KDL::JntArray> q;
        for (const auto &x : s.q)
        {
            q.push_back(toKdl(x));
        }
        KDL::JntSpaceInertiaMatrix m(7);
        int i = 0;
        for (auto _ : state)
        {
            kdl().dynamics->JntToMass(q[i], m);
            benchmark::DoNotOptimize(m.data.data());
            i = (i + 1) % count;
        }
    }

    void mujocoForwardKinematics(benchmark::State &state)
    {
        const Samples &s = samples();
        Mujoco &mj = mujoco();
        int i = 0;
        for (auto _ : state)
        {
            mj.set(s.q[i], s.dq[i]);
            mj_kinematics(mj.model, mj.data);
            benchmark::DoNotOptimize(mj.data->xpos[3 * mj.hand]);
            i = (i + 1) % count;
        }
    }

    void mujocoJacobian(benchmark::State &state)
    {
        const Samples &s = samples();
        Mujoco &mj = mujoco();
        std::vector<mjtNum> jp(3 * mj.model->nv), jr(3 * mj.model->nv);
        int i = 0;
        for (auto _ : state)
        {
            mj.set(s.q[i], s.dq[i]);
            mj_kinematics(mj.model, mj.data);
            mj_comPos(mj.model, mj.data);
            mj_jacBody(mj.model, mj.data, jp.data(), jr.data(), mj.hand);
            benchmark::DoNotOptimize(jp.data());
            i = (i + 1) % count;
        }
    }

    void mujocoInverseDynamics(benchmark::State &state)
    {
        const Samples &s = samples();
        Mujoco &mj = mujoco();
        int i = 0;
        for (auto _ : state)
        {
            mj.set(s.q[i], s.dq[i]);
            for (int k = 0; k < 7; ++k)
            {
                mj.data->qacc[k] = s.ddq[i][k];
            }
            mj_inverse(mj.model, mj.data);
            benchmark::DoNotOptimize(mj.data->qfrc_inverse[0]);
            i = (i + 1) % count;
        }
    }

    void mujocoForwardDynamics(benchmark::State &state)
    {
        const Samples &s = samples();
        Mujoco &mj = mujoco();
        int i = 0;
        for (auto _ : state)
        {
            mj.set(s.q[i], s.dq[i]);
            for (int k = 0; k < 7; ++k)
            {
                mj.data->qfrc_applied[k] = s.tau[i][k];
            }
            mj_forward(mj.model, mj.data);
            benchmark::DoNotOptimize(mj.data->qacc[0]);
            i = (i + 1) % count;
        }
    }

    void mujocoMassMatrix(benchmark::State &state)
    {
        const Samples &s = samples();
        Mujoco &mj = mujoco();
        int i = 0;
        for (auto _ : state)
        {
            mj.set(s.q[i], s.dq[i]);
            mj_kinematics(mj.model, mj.data);
            mj_comPos(mj.model, mj.data);
            mj_crb(mj.model, mj.data);
            benchmark::DoNotOptimize(mj.data->qM[0]);
            i = (i + 1) % count;
        }
    }

    }  // namespace

    void registerBenchmarks(const Samples &s, const std::string &urdf)
    {
        urdf_file = urdf;
        stored = s;
        benchmark::RegisterBenchmark("kdl/forward_kinematics", kdlForwardKinematics);
        benchmark::RegisterBenchmark("mujoco/forward_kinematics", mujocoForwardKinematics);
        benchmark::RegisterBenchmark("kdl/jacobian", kdlJacobian);
        benchmark::RegisterBenchmark("mujoco/jacobian", mujocoJacobian);
        benchmark::RegisterBenchmark("kdl/inverse_dynamics", kdlInverseDynamics);
        benchmark::RegisterBenchmark("mujoco/inverse_dynamics", mujocoInverseDynamics);
        benchmark::RegisterBenchmark("kdl/forward_dynamics", kdlForwardDynamics);
        benchmark::RegisterBenchmark("mujoco/forward_dynamics", mujocoForwardDynamics);
        benchmark::RegisterBenchmark("kdl/mass_matrix", kdlMassMatrix);
        benchmark::RegisterBenchmark("mujoco/mass_matrix", mujocoMassMatrix);
    }

    Reference reference(const Joints &q, const Joints &dq, const Joints &ddq, const std::string &urdf)
    {
        urdf_file = urdf;
        Reference r;
        KDL::JntArray tau(7);
        KDL::Wrenches none(kdl().chain.getNrOfSegments(), KDL::Wrench::Zero());
        kdl().id->CartToJnt(toKdl(q), toKdl(dq), toKdl(ddq), none, tau);
        KDL::JntSpaceInertiaMatrix m(7);
        kdl().dynamics->JntToMass(toKdl(q), m);
        Mujoco &mj = mujoco();
        mj.set(q, dq);
        for (int k = 0; k < 7; ++k)
        {
            mj.data->qacc[k] = ddq[k];
        }
        mj_inverse(mj.model, mj.data);
        std::vector<mjtNum> dense(49);
        mj_fullM(mj.model, dense.data(), mj.data->qM);
        for (int k = 0; k < 7; ++k)
        {
            r.kdl_tau[k] = tau(k);
            r.mujoco_tau[k] = mj.data->qfrc_inverse[k];
        }
        for (int a = 0; a < 7; ++a)
        {
            for (int b = 0; b < 7; ++b)
            {
                r.kdl_mass[7 * a + b] = m(a, b);
                r.mujoco_mass[7 * a + b] = dense[7 * a + b];
            }
        }
        return r;
    }
}  // namespace peers
