#include "ik_benchmark_peers.hpp"

#include <chrono>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <memory>
#include <stdexcept>

namespace peers
{
    namespace
    {
        struct Kdl
        {
            KDL::Chain chain;
            std::unique_ptr<KDL::ChainIkSolverPos_LMA> ik;
            std::unique_ptr<KDL::ChainFkSolverPos_recursive> fk;

            explicit Kdl(const std::string &urdf)
            {
                KDL::Tree tree;
                if (!kdl_parser::treeFromFile(urdf, tree) || !tree.getChain("panda_link0", "panda_hand_tcp", chain))
                {
                    throw std::runtime_error("KDL cannot build the Panda chain from " + urdf);
                }
                // eps 1e-12 (default 1e-5) so that KDL can reach the 1e-6 success threshold; other settings default.
                ik = std::make_unique<KDL::ChainIkSolverPos_LMA>(chain, 1e-12);
                fk = std::make_unique<KDL::ChainFkSolverPos_recursive>(chain);
            }
        };

        Kdl &kdl(const std::string &urdf)
        {
            static Kdl k(urdf);
            return k;
        }

        KDL::Frame toFrame(const std::array<double, 16> &m)
        {
            return KDL::Frame(KDL::Rotation(m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]), KDL::Vector(m[3], m[7], m[11]));
        }
    }  // namespace

    KdlIkResult solveKdl(const std::string &urdf, const std::array<double, 16> &target, const std::array<double, 7> &q0)
    {
        Kdl &k = kdl(urdf);
        KDL::JntArray init(7), out(7);
        for (int i = 0; i < 7; ++i)
        {
            init(i) = q0[i];
        }
        const KDL::Frame goal = toFrame(target);
        const auto start = std::chrono::steady_clock::now();
        const int code = k.ik->CartToJnt(init, goal, out);
        const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
        KdlIkResult r;
        for (int i = 0; i < 7; ++i)
        {
            r.q[i] = out(i);
        }
        r.code = code;
        r.microseconds = us;
        return r;
    }

    std::array<double, 16> kdlPose(const std::string &urdf, const std::array<double, 7> &q)
    {
        Kdl &k = kdl(urdf);
        KDL::JntArray a(7);
        for (int i = 0; i < 7; ++i)
        {
            a(i) = q[i];
        }
        KDL::Frame f;
        k.fk->JntToCart(a, f);
        std::array<double, 16> m{};
        for (int r = 0; r < 3; ++r)
        {
            for (int c = 0; c < 3; ++c)
            {
                m[4 * r + c] = f.M(r, c);
            }
            m[4 * r + 3] = f.p(r);
        }
        m[15] = 1.0;
        return m;
    }
}  // namespace peers
