#pragma once

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <deque>
#include <gafro/algebra/cga/ScrewLayout.hpp>
#include <gafro/physics/Inertia.hxx>
#include <gafro/physics/Twist.hxx>
#include <gafro/robot/Joint.hxx>
#include <gafro/robot/Link.hxx>
#include <gafro/robot/NearestNames.hxx>
#include <gafro/robot/System.hpp>
#include <gafro/robot/algorithm/RigidBodyDerivatives.hxx>
#include <gafro/robot/algorithm/RigidBodyModel.hxx>
#include <set>
#include <sstream>

namespace gafro
{
    inline SystemError::SystemError(const std::string &message, Element element, std::string name)
      : std::invalid_argument(message), element_(element), element_name_(std::move(name))
    {}

    inline SystemError::Element SystemError::element() const
    {
        return element_;
    }

    inline const std::string &SystemError::elementName() const
    {
        return element_name_;
    }

    namespace detail
    {
        template <class Named>
        std::vector<std::string> namesOf(const std::vector<Named> &elements)
        {
            std::vector<std::string> names;
            for (const Named &e : elements)
            {
                names.push_back(e.getName());
            }
            return names;
        }

        /// "; nearest: a, b" with the names nearest to one that does not exist, or nothing when none is near.
        inline std::string nearestNote(const std::string &name, const std::vector<std::string> &names)
        {
            const std::vector<std::string> nearest = nearestNames(name, names);
            return nearest.empty() ? std::string() : "; nearest: " + joinNames(nearest);
        }
    }  // namespace detail

    template <class T>
    System<T>::System(std::string name) : name_(std::move(name))
    {}

    template <class T>
    const std::string &System<T>::getName() const
    {
        return name_;
    }

    template <class T>
    void System<T>::addLink(const Link<T> &link)
    {
        if (link_index_.count(link.getName()))
        {
            throw SystemError("System::addLink: a link named '" + link.getName() + "' exists already", SystemError::Element::link, link.getName());
        }
        link_index_[link.getName()] = static_cast<int>(links_.size());
        links_.push_back(link);
        finalized_ = false;
    }

    template <class T>
    void System<T>::addJoint(const Joint<T> &joint)
    {
        if (joint_index_.count(joint.getName()))
        {
            throw SystemError("System::addJoint: a joint named '" + joint.getName() + "' exists already", SystemError::Element::joint, joint.getName());
        }
        joint_index_[joint.getName()] = static_cast<int>(joints_.size());
        joints_.push_back(joint);
        finalized_ = false;
    }

    template <class T>
    Joint<T> &System<T>::jointToEdit(const std::string &joint, const char *call)
    {
        if (!joint_index_.count(joint))
        {
            throw SystemError(std::string(call) + ": " + unknownNameMessage("joint", "joints", joint, detail::namesOf(joints_)));
        }
        finalized_ = false;
        return joints_[joint_index_.at(joint)];
    }

    template <class T>
    void System<T>::setJointParent(const std::string &joint, const std::string &link)
    {
        jointToEdit(joint, "System::setJointParent").setParentLink(link);
    }

    template <class T>
    void System<T>::setJointChild(const std::string &joint, const std::string &link)
    {
        jointToEdit(joint, "System::setJointChild").setChildLink(link);
    }

    template <class T>
    void System<T>::finalize()
    {
        finalized_ = false;
        if (links_.empty())
        {
            throw SystemError("System '" + name_ + "': it has no links");
        }
        std::map<std::string, std::string> parent_joint;  // child link -> joint
        validateJoints(parent_joint);
        validateInertias();
        findRoot(parent_joint);
        buildBodies();
        resolveFollowers();
        model_.prepare();
        finalized_ = true;
    }

    template <class T>
    void System<T>::validateInertias() const
    {
        for (const Link<T> &l : links_)
        {
            try
            {
                l.getInertia().validate("link '" + l.getName() + "'", inertia_policy_ != InertiaPolicy::strict);
            }
            catch (const std::invalid_argument &e)
            {
                throw SystemError(e.what(), SystemError::Element::link, l.getName());
            }
        }
    }

    template <class T>
    void System<T>::validateJoints(std::map<std::string, std::string> &parent_joint) const
    {
        // Joints: existing parent and child, moving joints with non-zero finite axes (setAxis normalised
        // them) and ordered limits.
        for (const Joint<T> &j : joints_)
        {
            validateConnection(j, parent_joint);
            parent_joint[j.getChildLink()] = j.getName();
            if (!j.isMoving())
            {
                continue;
            }
            validateMotion(j);
            if (j.isFollower())
            {
                validateMimic(j);
            }
        }
    }

    template <class T>
    void System<T>::failJoint(const Joint<T> &joint, const std::string &problem)
    {
        const std::string where = "joint '" + joint.getName() + "'";
        throw SystemError(where + ": " + problem, SystemError::Element::joint, joint.getName());
    }

    template <class T>
    void System<T>::validateConnection(const Joint<T> &j, const std::map<std::string, std::string> &parent_joint) const
    {
        if (j.getParentLink().empty() || j.getChildLink().empty())
        {
            failJoint(j, "parent and child links must both be set");
        }
        if (!link_index_.count(j.getParentLink()))
        {
            failJoint(j,
                      "its parent link '" + j.getParentLink() + "' does not exist" + detail::nearestNote(j.getParentLink(), detail::namesOf(links_)));
        }
        if (!link_index_.count(j.getChildLink()))
        {
            failJoint(j, "its child link '" + j.getChildLink() + "' does not exist" + detail::nearestNote(j.getChildLink(), detail::namesOf(links_)));
        }
        if (j.getParentLink() == j.getChildLink())
        {
            failJoint(j, "it connects link '" + j.getParentLink() + "' to itself");
        }
        if (parent_joint.count(j.getChildLink()))
        {
            failJoint(j, "link '" + j.getChildLink() + "' is already the child of joint '" + parent_joint.at(j.getChildLink()) +
                           "' (a link has one parent joint)");
        }
    }

    template <class T>
    void System<T>::validateMotion(const Joint<T> &j) const
    {
        const auto &a = j.getAxis();
        using std::isfinite;
        const auto x = valueOf(a.x()), y = valueOf(a.y()), z = valueOf(a.z());
        if (!isfinite(x) || !isfinite(y) || !isfinite(z) || (x == 0 && y == 0 && z == 0))
        {
            std::ostringstream s;
            s << "the axis must be a non-zero finite vector, got (" << x << ", " << y << ", " << z << ")";
            failJoint(j, s.str());
        }
        const JointLimits<T> &l = j.getLimits();
        if (!(valueOf(l.lower) <= valueOf(l.upper)))
        {
            std::ostringstream s;
            s << "lower limit " << valueOf(l.lower) << " is above upper limit " << valueOf(l.upper);
            failJoint(j, s.str());
        }
        for (const auto &[name, value] : { std::pair<const char *, T>{ "velocity", l.velocity }, std::pair<const char *, T>{ "effort", l.effort } })
        {
            if (!(valueOf(value) >= 0))
            {
                std::ostringstream s;
                s << name << " limit must be >= 0 (infinite when there is none), got " << valueOf(value);
                failJoint(j, s.str());
            }
        }
    }

    template <class T>
    void System<T>::validateMimic(const Joint<T> &j) const
    {
        using std::isfinite;
        const JointMimic<T> &m = *j.getMimic();
        if (!isfinite(valueOf(m.multiplier)) || !isfinite(valueOf(m.offset)))
        {
            std::ostringstream s;
            s << "its mimic of joint '" << m.joint << "' needs a finite multiplier and offset, got " << valueOf(m.multiplier) << " and "
              << valueOf(m.offset);
            failJoint(j, s.str());
        }
        if (!joint_index_.count(m.joint))
        {
            failJoint(j, "it mimics joint '" + m.joint + "', which does not exist" + detail::nearestNote(m.joint, detail::namesOf(joints_)));
        }
    }

    template <class T>
    void System<T>::findRoot(const std::map<std::string, std::string> &parent_joint)
    {
        // One root; every link reachable from it (otherwise a cycle, since each link has one parent).
        std::vector<std::string> roots;
        for (const Link<T> &l : links_)
        {
            if (!parent_joint.count(l.getName()))
            {
                roots.push_back(l.getName());
            }
        }
        if (roots.empty())
        {
            throw SystemError("System '" + name_ + "': no root link (every link has a parent joint, so the joints form a cycle)");
        }
        if (roots.size() > 1)
        {
            std::string list;
            for (const auto &r : roots)
            {
                list += (list.empty() ? "'" : ", '") + r + "'";
            }
            throw SystemError("System '" + name_ + "': several root links (" + list + "); a system is one tree", SystemError::Element::link, roots[1]);
        }
        root_ = roots.front();
    }

    template <class T>
    void System<T>::buildBodies()
    {
        // Breadth first from the root: a body per moving joint, parents before children; links attached by
        // fixed joints join their parent's body.
        std::map<std::string, std::vector<int>> children;  // link -> joints
        for (int k = 0; k < static_cast<int>(joints_.size()); ++k)
        {
            children[joints_[k].getParentLink()].push_back(k);
        }
        link_body_.assign(links_.size(), -1);
        link_offset_.assign(links_.size(), Motor<T>());
        model_.bodies.clear();
        moving_joint_names_.clear();
        std::vector<bool> visited(links_.size(), false);
        std::deque<std::string> queue{ root_ };
        visited[link_index_.at(root_)] = true;
        while (!queue.empty())
        {
            const std::string link = queue.front();
            queue.pop_front();
            const int li = link_index_.at(link);
            for (int k : children[link])
            {
                const Joint<T> &j = joints_[k];
                const int ci = link_index_.at(j.getChildLink());
                if (visited[ci])
                {
                    throw SystemError("joint '" + j.getName() + "': it closes a cycle at link '" + j.getChildLink() + "'", SystemError::Element::joint, j.getName());
                }
                visited[ci] = true;
                const Motor<T> frame(link_offset_[li] * j.getFrame());
                if (j.isMoving())
                {
                    detail::Body<T> body;
                    body.parent = link_body_[li];
                    body.type = j.getType();
                    body.axis = j.getAxis();
                    body.origin = frame;
                    body.joint = j.getName();
                    body.link = j.getChildLink();
                    link_body_[ci] = static_cast<int>(model_.bodies.size());
                    link_offset_[ci] = Motor<T>();
                    model_.bodies.push_back(body);
                    moving_joint_names_.push_back(j.getName());
                }
                else
                {
                    link_body_[ci] = link_body_[li];
                    link_offset_[ci] = frame;
                }
                queue.push_back(j.getChildLink());
            }
        }
        for (int li = 0; li < static_cast<int>(links_.size()); ++li)
        {
            if (!visited[li])
            {
                throw SystemError("link '" + links_[li].getName() + "': not connected to the root '" + root_ + "' (the joints above it form a cycle)",
                                  SystemError::Element::link, links_[li].getName());
            }
            if (link_body_[li] >= 0)
            {
                detail::Body<T> &body = model_.bodies[link_body_[li]];
                body.inertia = body.inertia + links_[li].getInertia().transformed(link_offset_[li]);
            }
        }
    }

    template <class T>
    void System<T>::resolveFollowers()
    {
        // The independent joints are the moving joints that follow none, in body order.
        joint_names_.clear();
        std::map<std::string, int> independent;
        for (const std::string &name : moving_joint_names_)
        {
            if (!joints_[joint_index_.at(name)].isFollower())
            {
                independent[name] = static_cast<int>(joint_names_.size());
                joint_names_.push_back(name);
            }
        }
        coupling_.clear();
        has_followers_ = joint_names_.size() != moving_joint_names_.size();
        for (const std::string &name : moving_joint_names_)
        {
            coupling_.push_back(resolveFollower(joints_[joint_index_.at(name)], independent));
        }
    }

    template <class T>
    auto System<T>::resolveFollower(const Joint<T> &joint, const std::map<std::string, int> &independent) const -> Coupling
    {
        Coupling c;
        if (!joint.isFollower())
        {
            c.index = independent.at(joint.getName());
            return c;
        }
        // q_joint = multiplier * q_current + offset while walking up the mimics to a joint that follows none.
        std::vector<std::string> path = { joint.getName() };
        const Joint<T> *current = &joint;
        while (current->isFollower())
        {
            const JointMimic<T> &m = *current->getMimic();
            if (std::find(path.begin(), path.end(), m.joint) != path.end())
            {
                std::string cycle;
                for (const std::string &p : path)
                {
                    cycle += "'" + p + "' -> ";
                }
                throw SystemError("joint '" + joint.getName() + "': its mimic joints form a cycle (" + cycle + "'" + m.joint +
                                    "'); a follower needs a master that follows none",
                                  SystemError::Element::joint, joint.getName());
            }
            c.offset = c.offset + c.multiplier * m.offset;
            c.multiplier = c.multiplier * m.multiplier;
            path.push_back(m.joint);
            current = &joints_[joint_index_.at(m.joint)];
        }
        if (current->isMoving())
        {
            c.index = independent.at(current->getName());
        }
        else
        {
            c.index = -1;  // the master is fixed at 0: the follower stays at its offset
            c.multiplier = T(0);
        }
        return c;
    }

    template <class T>
    void System<T>::setInertiaPolicy(InertiaPolicy policy)
    {
        inertia_policy_ = policy;
        finalized_ = false;
    }

    template <class T>
    InertiaPolicy System<T>::getInertiaPolicy() const
    {
        return inertia_policy_;
    }

    template <class T>
    bool System<T>::isFinalized() const
    {
        return finalized_;
    }

    template <class T>
    void System<T>::addKinematicChain(const std::string &name, const std::string &tip_joint)
    {
        requireFinalized("System::addKinematicChain");
        if (!joint_index_.count(tip_joint))
        {
            throw SystemError("System::addKinematicChain: " + unknownNameMessage("joint", "joints", tip_joint, detail::namesOf(joints_)));
        }
        std::map<std::string, int> parent_joint;
        for (int k = 0; k < static_cast<int>(joints_.size()); ++k)
        {
            parent_joint[joints_[k].getChildLink()] = k;
        }
        std::vector<std::string> all, moving;
        int k = joint_index_.at(tip_joint);
        for (std::size_t guard = 0; guard <= joints_.size(); ++guard)
        {
            all.insert(all.begin(), joints_[k].getName());
            if (joints_[k].isMoving())
            {
                moving.insert(moving.begin(), joints_[k].getName());
            }
            const auto up = parent_joint.find(joints_[k].getParentLink());
            if (up == parent_joint.end())
            {
                break;
            }
            k = up->second;
        }
        chains_[name] = KinematicChain<T>(tip_joint, all, moving);
    }

    template <class T>
    const KinematicChain<T> &System<T>::getKinematicChain(const std::string &name) const
    {
        const auto c = chains_.find(name);
        if (c == chains_.end())
        {
            std::vector<std::string> chains;
            for (const auto &[chain, _] : chains_)
            {
                chains.push_back(chain);
            }
            throw SystemError("System::getKinematicChain: " + unknownNameMessage("chain", "chains", name, chains));
        }
        return c->second;
    }

    template <class T>
    const std::vector<Link<T>> &System<T>::getLinks() const
    {
        return links_;
    }

    template <class T>
    const std::vector<Joint<T>> &System<T>::getJoints() const
    {
        return joints_;
    }

    template <class T>
    const Link<T> &System<T>::getLink(const std::string &name) const
    {
        if (!link_index_.count(name))
        {
            throw SystemError("System::getLink: " + unknownNameMessage("link", "links", name, detail::namesOf(links_)));
        }
        return links_[link_index_.at(name)];
    }

    template <class T>
    const Joint<T> &System<T>::getJoint(const std::string &name) const
    {
        if (!joint_index_.count(name))
        {
            throw SystemError("System::getJoint: " + unknownNameMessage("joint", "joints", name, detail::namesOf(joints_)));
        }
        return joints_[joint_index_.at(name)];
    }

    template <class T>
    bool System<T>::hasLink(const std::string &name) const
    {
        return link_index_.count(name) > 0;
    }

    template <class T>
    bool System<T>::hasJoint(const std::string &name) const
    {
        return joint_index_.count(name) > 0;
    }

    template <class T>
    const std::string &System<T>::getRootLink() const
    {
        requireFinalized("System::getRootLink");
        return root_;
    }

    template <class T>
    int System<T>::getDoF() const
    {
        requireFinalized("System::getDoF");
        return static_cast<int>(joint_names_.size());
    }

    template <class T>
    const std::vector<std::string> &System<T>::getJointNames() const
    {
        requireFinalized("System::getJointNames");
        return joint_names_;
    }

    template <class T>
    const std::vector<std::string> &System<T>::getMovingJointNames() const
    {
        requireFinalized("System::getMovingJointNames");
        return moving_joint_names_;
    }

    template <class T>
    auto System<T>::getMovingJointPositions(const Vector &q) const -> Vector
    {
        checkSize(q, "System::getMovingJointPositions", "q");
        if (!has_followers_)
        {
            return q;
        }
        Vector all(static_cast<Eigen::Index>(coupling_.size()));
        for (std::size_t b = 0; b < coupling_.size(); ++b)
        {
            const Coupling &c = coupling_[b];
            all(static_cast<Eigen::Index>(b)) = (c.index >= 0 ? T(c.multiplier * q(c.index)) : T(0)) + c.offset;
        }
        return all;
    }

    template <class T>
    auto System<T>::getCouplingMatrix() const -> Matrix
    {
        requireFinalized("System::getCouplingMatrix");
        Matrix g = Matrix::Zero(static_cast<Eigen::Index>(coupling_.size()), getDoF());
        for (std::size_t b = 0; b < coupling_.size(); ++b)
        {
            if (coupling_[b].index >= 0)
            {
                g(static_cast<Eigen::Index>(b), coupling_[b].index) = coupling_[b].multiplier;
            }
        }
        return g;
    }

    template <class T>
    bool System<T>::hasFollowers() const
    {
        requireFinalized("System::hasFollowers");
        return has_followers_;
    }

    template <class T>
    const std::vector<std::string> &System<T>::getWarnings() const
    {
        return warnings_;
    }

    template <class T>
    void System<T>::addWarning(std::string warning)
    {
        warnings_.push_back(std::move(warning));
    }

    template <class T>
    auto System<T>::expandRates(const Vector &dq) const -> Vector
    {
        Vector all(static_cast<Eigen::Index>(coupling_.size()));
        for (std::size_t b = 0; b < coupling_.size(); ++b)
        {
            const Coupling &c = coupling_[b];
            all(static_cast<Eigen::Index>(b)) = c.index >= 0 ? T(c.multiplier * dq(c.index)) : T(0);
        }
        return all;
    }

    template <class T>
    auto System<T>::reduceForces(const Vector &tau_all) const -> Vector
    {
        Vector tau = Vector::Zero(getDoF());
        for (std::size_t b = 0; b < coupling_.size(); ++b)
        {
            const Coupling &c = coupling_[b];
            if (c.index >= 0)
            {
                tau(c.index) += c.multiplier * tau_all(static_cast<Eigen::Index>(b));
            }
        }
        return tau;
    }

    template <class T>
    void System<T>::requireFinalized(const char *what) const
    {
        if (!finalized_)
        {
            throw SystemError(std::string(what) + ": call finalize() on system '" + name_ + "' first");
        }
    }

    template <class T>
    void System<T>::checkSize(const Vector &v, const char *what, const char *argument) const
    {
        if (v.size() != getDoF())
        {
            throw std::invalid_argument(std::string(what) + ": " + argument + " has size " + std::to_string(v.size()) + ", expected " +
                                        std::to_string(getDoF()) + " (the degrees of freedom of '" + name_ + "')");
        }
    }

    template <class T>
    std::pair<int, Motor<T>> System<T>::getLinkPlacement(const std::string &link) const
    {
        requireFinalized("System::getLinkPlacement");
        const int li = link_index_.at(getLink(link).getName());
        return { link_body_[li], link_offset_[li] };
    }

    template <class T>
    System<T> System<T>::withJointsFixed(const std::vector<std::string> &joints, const Vector &q) const
    {
        checkSize(q, "System::withJointsFixed", "q");
        std::set<std::string> fixed;
        for (const std::string &name : joints)
        {
            if (!getJoint(name).isMoving())
            {
                throw SystemError("System::withJointsFixed: joint '" + name + "' is " + toString(getJoint(name).getType()) + ", not a moving joint",
                                  SystemError::Element::joint, name);
            }
            fixed.insert(name);
        }
        // A follower moves with its master: once the master is fixed, so is the follower (and its followers).
        for (bool changed = true; changed;)
        {
            changed = false;
            for (const std::string &name : moving_joint_names_)
            {
                const Joint<T> &j = getJoint(name);
                if (j.isFollower() && !fixed.count(name) && fixed.count(j.getMimic()->joint))
                {
                    changed = fixed.insert(name).second || changed;
                }
            }
        }
        const Vector all = getMovingJointPositions(q);
        System out(name_);
        out.setInertiaPolicy(inertia_policy_);
        for (const Link<T> &link : links_)
        {
            out.addLink(link);
        }
        for (const Joint<T> &j : joints_)
        {
            if (!fixed.count(j.getName()))
            {
                out.addJoint(j);
                continue;
            }
            const auto at = std::find(moving_joint_names_.begin(), moving_joint_names_.end(), j.getName()) - moving_joint_names_.begin();
            Joint<T> rigid(j.getName(), JointType::fixed);
            rigid.setFrame(j.getMotor(all(at)));
            rigid.setParentLink(j.getParentLink());
            rigid.setChildLink(j.getChildLink());
            out.addJoint(rigid);
        }
        for (const std::string &w : warnings_)
        {
            out.addWarning(w);
        }
        out.configurations_ = configurations_;
        out.finalize();
        return out;
    }

    template <class T>
    void System<T>::setNamedConfiguration(const std::string &name, const std::map<std::string, T> &positions)
    {
        requireFinalized("System::setNamedConfiguration");
        if (name.empty())
        {
            throw SystemError("System::setNamedConfiguration: a configuration needs a name");
        }
        const std::string where = "System::setNamedConfiguration: configuration '" + name + "': ";
        for (const auto &[joint, position] : positions)
        {
            if (!hasJoint(joint))
            {
                throw SystemError(where + unknownNameMessage("joint", "joints", joint, detail::namesOf(joints_)), SystemError::Element::joint, joint);
            }
            const Joint<T> &j = getJoint(joint);
            if (!j.isMoving())
            {
                throw SystemError(where + "joint '" + joint + "' is " + toString(j.getType()) + ", not a moving joint", SystemError::Element::joint,
                                  joint);
            }
            if (j.isFollower())
            {
                throw SystemError(where + "joint '" + joint + "' follows joint '" + j.getMimic()->joint +
                                    "' (a mimic joint): give the position of '" + j.getMimic()->joint + "'",
                                  SystemError::Element::joint, joint);
            }
            const auto value = valueOf(position);
            if (!(value >= valueOf(j.getLimits().lower) && value <= valueOf(j.getLimits().upper)))
            {
                std::ostringstream message;
                message << where << "joint '" << joint << "' at " << value << " is outside its limits [" << valueOf(j.getLimits().lower) << ", "
                        << valueOf(j.getLimits().upper) << "]";
                throw SystemError(message.str(), SystemError::Element::joint, joint);
            }
        }
        configurations_[name] = positions;
    }

    template <class T>
    bool System<T>::hasNamedConfiguration(const std::string &name) const
    {
        return configurations_.count(name) > 0;
    }

    template <class T>
    std::vector<std::string> System<T>::getNamedConfigurationNames() const
    {
        std::vector<std::string> names;
        for (const auto &entry : configurations_)
        {
            names.push_back(entry.first);
        }
        return names;
    }

    template <class T>
    auto System<T>::getNamedConfiguration(const std::string &name) const -> Vector
    {
        requireFinalized("System::getNamedConfiguration");
        const auto c = configurations_.find(name);
        if (c == configurations_.end())
        {
            throw SystemError("System::getNamedConfiguration: " +
                              unknownNameMessage("configuration", "configurations", name, getNamedConfigurationNames()));
        }
        Vector q(getDoF());
        for (int i = 0; i < getDoF(); ++i)
        {
            const Joint<T> &j = getJoint(joint_names_[static_cast<std::size_t>(i)]);
            const auto given = c->second.find(j.getName());
            using std::clamp;
            q(i) = given != c->second.end() ? given->second : clamp(T(0), j.getLimits().lower, j.getLimits().upper);
        }
        return q;
    }

    template <class T>
    auto System<T>::getNamedConfigurations() const -> const std::map<std::string, std::map<std::string, T>> &
    {
        return configurations_;
    }

    template <class T>
    System<T> System<T>::subtree(const std::string &link) const
    {
        (void)getLink(link);  // names the nearest links when there is none
        System out(name_);
        out.setInertiaPolicy(inertia_policy_);
        std::deque<std::string> queue{ link };
        out.addLink(getLink(link));
        while (!queue.empty())
        {
            const std::string parent = queue.front();
            queue.pop_front();
            for (const Joint<T> &j : joints_)
            {
                if (j.getParentLink() == parent)
                {
                    out.addLink(getLink(j.getChildLink()));
                    out.addJoint(j);
                    queue.push_back(j.getChildLink());
                }
            }
        }
        // A follower whose independent master is above `link` (directly or through other followers) follows a joint
        // the subtree does not have: it stays where its coupling puts it for that master at 0, as a fixed joint.
        for (std::size_t b = 0; b < moving_joint_names_.size(); ++b)
        {
            const Joint<T> &j = getJoint(moving_joint_names_[b]);
            const Coupling &c = coupling_[b];
            if (out.hasJoint(j.getName()) && j.isFollower() && c.index >= 0 && !out.hasJoint(joint_names_[static_cast<std::size_t>(c.index)]))
            {
                Joint<T> rigid(j.getName(), JointType::fixed);
                rigid.setFrame(j.getMotor(c.offset));
                rigid.setParentLink(j.getParentLink());
                rigid.setChildLink(j.getChildLink());
                out.joints_[out.joint_index_.at(j.getName())] = rigid;
            }
        }
        for (const std::string &w : warnings_)
        {
            out.addWarning(w);
        }
        out.configurations_ = configurations_;
        out.finalize();
        return out;
    }

    template <class T>
    Motor<T> System<T>::computeLinkMotor(const std::string &link, const Vector &q) const
    {
        checkSize(q, "System::computeLinkMotor", "q");
        const auto [body, offset] = getLinkPlacement(link);
        if (body < 0)
        {
            return offset;
        }
        return Motor<T>(model_.bodyMotors(getMovingJointPositions(q))[body] * offset);
    }

    template <class T>
    std::vector<Motor<T>> System<T>::computeLinkMotors(const Vector &q) const
    {
        checkSize(q, "System::computeLinkMotors", "q");
        const auto bodies = model_.bodyMotors(getMovingJointPositions(q));
        std::vector<Motor<T>> out;
        for (std::size_t li = 0; li < links_.size(); ++li)
        {
            out.push_back(link_body_[li] < 0 ? link_offset_[li] : Motor<T>(bodies[link_body_[li]] * link_offset_[li]));
        }
        return out;
    }

    template <class T>
    auto System<T>::computeLinkJacobian(const std::string &link, const Vector &q, ReferenceFrame frame) const -> Matrix
    {
        checkSize(q, "System::computeLinkJacobian", "q");
        const auto [body, offset] = getLinkPlacement(link);
        Matrix j = Matrix::Zero(6, getDoF());
        if (body < 0)
        {
            return j;
        }
        const auto frames = model_.bodyMotors(getMovingJointPositions(q));
        const Motor<T> pose(frames[body] * offset);
        const Vector3 p = pose.getTranslation();
        const Eigen::Matrix<T, 3, 3> to_link = pose.getRotor().toRotationMatrix().transpose();
        // Each joint above the link: a revolute axis a (in the root's axes, through the joint origin o) moves
        // the point at the root origin with o x a, the link origin with a x (p - o); a prismatic one with a.
        for (int b = body; b >= 0; b = model_.bodies[b].parent)
        {
            const Coupling &c = coupling_[static_cast<std::size_t>(b)];
            if (c.index < 0)
            {
                continue;
            }
            const detail::Body<T> &bb = model_.bodies[b];
            const Vector3 axis = frames[b].getRotor().quaternion() * bb.axis;
            Vector3 w = Vector3::Zero(), v = axis;
            if (bb.type != JointType::prismatic)
            {
                w = axis;
                v = frames[b].getTranslation().cross(axis);
            }
            if (frame != ReferenceFrame::world)
            {
                v += w.cross(p);
            }
            if (frame == ReferenceFrame::local)
            {
                w = to_link * w;
                v = to_link * v;
            }
            j.col(c.index) += c.multiplier * ScrewLayout<T>::coefficients(w, v);
        }
        return j;
    }

    template <class T>
    detail::BodyArray<detail::Vector6<T>, Eigen::Dynamic> System<T>::externalForces(const std::map<std::string, Wrench<T>> &wrenches) const
    {
        auto forces = model_.makeForces();
        for (const auto &[link, wrench] : wrenches)
        {
            const auto [body, offset] = getLinkPlacement(link);
            if (body < 0)
            {
                continue;  // a wrench on the fixed base does not move the system
            }
            // The wrench in the body frame: the link frame's pose in the body frame is `offset`.
            const Motor<T> inverse = offset.inverse();
            const Wrench<T> w = wrench.expressedIn(inverse);
            forces[body] += w.toEigen();
        }
        return forces;
    }

    template <class T>
    auto System<T>::computeJointTorques(const Vector &q, const Vector &dq, const Vector &ddq, const Vector3 &gravity,
                                        const std::map<std::string, Wrench<T>> &wrenches) const -> Vector
    {
        checkSize(q, "System::computeJointTorques", "q");
        checkSize(dq, "System::computeJointTorques", "dq");
        checkSize(ddq, "System::computeJointTorques", "ddq");
        const auto forces = wrenches.empty() ? detail::BodyArray<detail::Vector6<T>, Eigen::Dynamic>() : externalForces(wrenches);
        const auto *external = wrenches.empty() ? nullptr : &forces;
        if (!has_followers_)
        {
            return model_.inverseDynamics(q, dq, ddq, gravity, external);
        }
        return reduceForces(model_.inverseDynamics(getMovingJointPositions(q), expandRates(dq), expandRates(ddq), gravity, external));
    }

    template <class T>
    auto System<T>::computeJointTorquesDerivatives(const Vector &q, const Vector &dq, const Vector &ddq, const Vector3 &gravity,
                                                   const std::map<std::string, Wrench<T>> &wrenches) const -> JointTorquesDerivatives<T>
    {
        checkSize(q, "System::computeJointTorquesDerivatives", "q");
        checkSize(dq, "System::computeJointTorquesDerivatives", "dq");
        checkSize(ddq, "System::computeJointTorquesDerivatives", "ddq");
        const auto forces = wrenches.empty() ? detail::BodyArray<detail::Vector6<T>, Eigen::Dynamic>() : externalForces(wrenches);
        const auto *external = wrenches.empty() ? nullptr : &forces;
        JointTorquesDerivatives<T> out;
        if (!has_followers_)
        {
            out.tau = detail::inverseDynamicsDerivatives(model_, q, dq, ddq, gravity, external, out.dq, out.dv);
            return out;
        }
        // q_all = G q + offset, dq_all = G dq, ddq_all = G ddq and tau = G^T tau_all: the chain rule gives G^T (.) G.
        Matrix dq_all, dv_all;
        out.tau = reduceForces(detail::inverseDynamicsDerivatives(model_, getMovingJointPositions(q), expandRates(dq), expandRates(ddq), gravity,
                                                                  external, dq_all, dv_all));
        const Matrix g = getCouplingMatrix();
        out.dq = g.transpose() * dq_all * g;
        out.dv = g.transpose() * dv_all * g;
        return out;
    }

    template <class T>
    auto System<T>::computeJointAccelerations(const Vector &q, const Vector &dq, const Vector &tau, const Vector3 &gravity,
                                              const std::map<std::string, Wrench<T>> &wrenches) const -> Vector
    {
        checkSize(q, "System::computeJointAccelerations", "q");
        checkSize(dq, "System::computeJointAccelerations", "dq");
        checkSize(tau, "System::computeJointAccelerations", "tau");
        const auto forces = wrenches.empty() ? detail::BodyArray<detail::Vector6<T>, Eigen::Dynamic>() : externalForces(wrenches);
        const auto *external = wrenches.empty() ? nullptr : &forces;
        if (!has_followers_)
        {
            return model_.forwardDynamics(q, dq, tau, gravity, external);
        }
        // In the independent coordinates: M ddq = tau - b with M = G^T M_all G and b = G^T ID_all(q, G dq, 0).
        const Vector all = getMovingJointPositions(q);
        const Vector bias = reduceForces(model_.inverseDynamics(all, expandRates(dq), Vector::Zero(all.size()), gravity, external));
        return detail::solveMassMatrix(getMassMatrix(q), Vector(tau - bias), joint_names_);
    }

    template <class T>
    auto System<T>::computeJointAccelerationsDerivatives(const Vector &q, const Vector &dq, const Vector &tau, const Vector3 &gravity,
                                                         const std::map<std::string, Wrench<T>> &wrenches) const -> JointAccelerationsDerivatives<T>
    {
        checkSize(q, "System::computeJointAccelerationsDerivatives", "q");
        checkSize(dq, "System::computeJointAccelerationsDerivatives", "dq");
        checkSize(tau, "System::computeJointAccelerationsDerivatives", "tau");
        JointAccelerationsDerivatives<T> out;
        if (!has_followers_)
        {
            const auto forces = wrenches.empty() ? detail::BodyArray<detail::Vector6<T>, Eigen::Dynamic>() : externalForces(wrenches);
            const auto *external = wrenches.empty() ? nullptr : &forces;
            detail::forwardDynamicsDerivatives(model_, q, dq, tau, gravity, external, out.ddq, out.dq, out.dv, out.dtau);
            return out;
        }
        // In the independent coordinates: ddq as computeJointAccelerations finds it (which checks G^T M G and names a
        // singular joint), the torques' derivatives there, and (G^T M G)^-1 by Eigen's Cholesky factorisation.
        out.ddq = computeJointAccelerations(q, dq, tau, gravity, wrenches);
        const JointTorquesDerivatives<T> torques = computeJointTorquesDerivatives(q, dq, out.ddq, gravity, wrenches);
        out.dtau = Eigen::LLT<Matrix>(getMassMatrix(q)).solve(Matrix::Identity(getDoF(), getDoF()));
        out.dq.noalias() = -out.dtau * torques.dq;
        out.dv.noalias() = -out.dtau * torques.dv;
        return out;
    }

    template <class T>
    auto System<T>::getMassMatrix(const Vector &q) const -> Matrix
    {
        checkSize(q, "System::getMassMatrix", "q");
        if (!has_followers_)
        {
            return model_.massMatrix(q);
        }
        const Matrix g = getCouplingMatrix();
        return g.transpose() * model_.massMatrix(getMovingJointPositions(q)) * g;
    }

    template <class T>
    auto System<T>::computeMinverse(const Vector &q) const -> Matrix
    {
        checkSize(q, "System::computeMinverse", "q");
        if (!has_followers_)
        {
            return detail::inverseMassMatrix(model_, q);
        }
        // G^T M G, checked as computeJointAccelerations checks it (the same Cholesky pivots, the same error naming the
        // joint), then inverted by Eigen's Cholesky factorisation.
        const Matrix m = getMassMatrix(q);
        (void)detail::solveMassMatrix(m, Vector(Vector::Zero(m.rows())), joint_names_);
        return Eigen::LLT<Matrix>(m).solve(Matrix::Identity(m.rows(), m.cols()));
    }

    template <class T>
    const detail::RigidBodyModel<T, Eigen::Dynamic> &System<T>::getModel() const
    {
        requireFinalized("System::getModel");
        return model_;
    }

    namespace detail
    {
        /// A scalar in another scalar type: constructed where it can be (double to float, to an automatic-differentiation
        /// scalar), else through its value (an automatic-differentiation scalar to double).
        template <class U, class T>
        U scalarCast(const T &x)
        {
            if constexpr (std::is_constructible_v<U, const T &>)
            {
                return U(x);
            }
            else
            {
                return U(valueOf(x));
            }
        }

        template <class U, class T, int R, int C>
        Eigen::Matrix<U, R, C> matrixCast(const Eigen::Matrix<T, R, C> &m)
        {
            return m.unaryExpr([](const T &x) { return scalarCast<U>(x); });
        }

        template <class U, class T>
        Motor<U> motorCast(const Motor<T> &motor)
        {
            Motor<U> out;
            out.vector() = matrixCast<U>(motor.vector());
            return out;
        }

        template <class U, class T>
        Link<U> linkCast(const Link<T> &link)
        {
            Link<U> out(link.getName());
            const Inertia<T> &i = link.getInertia();
            out.setInertia(Inertia<U>(scalarCast<U>(i.mass()), matrixCast<U>(i.centerOfMass()), matrixCast<U>(i.tensorAboutCenterOfMass())));
            for (const LinkVisual<T> &v : link.getVisuals())
            {
                LinkVisual<U> visual{ v.type, motorCast<U>(v.origin), {}, v.filename };
                for (const auto &[key, values] : v.parameters)
                {
                    std::vector<U> &converted = visual.parameters[key];
                    for (const T &x : values)
                    {
                        converted.push_back(scalarCast<U>(x));
                    }
                }
                out.addVisual(visual);
            }
            return out;
        }

        template <class U, class T>
        Joint<U> jointCast(const Joint<T> &joint)
        {
            Joint<U> out(joint.getName(), joint.getType());
            out.setFrame(motorCast<U>(joint.getFrame()));
            out.setAxis(matrixCast<U>(joint.getAxis()));
            const JointLimits<T> &l = joint.getLimits();
            out.setLimits(JointLimits<U>{ scalarCast<U>(l.lower), scalarCast<U>(l.upper), scalarCast<U>(l.velocity), scalarCast<U>(l.effort) });
            if (const auto &mimic = joint.getMimic())
            {
                out.setMimic(JointMimic<U>{ mimic->joint, scalarCast<U>(mimic->multiplier), scalarCast<U>(mimic->offset) });
            }
            out.setParentLink(joint.getParentLink());
            out.setChildLink(joint.getChildLink());
            return out;
        }
    }  // namespace detail

    template <class T>
    template <class U>
    System<U> System<T>::cast() const
    {
        System<U> out(name_);
        for (const Link<T> &link : links_)
        {
            out.addLink(detail::linkCast<U>(link));
        }
        for (const Joint<T> &joint : joints_)
        {
            out.addJoint(detail::jointCast<U>(joint));
        }
        for (const std::string &warning : warnings_)
        {
            out.addWarning(warning);
        }
        out.setInertiaPolicy(inertia_policy_);
        if (finalized_)
        {
            out.finalize();
            for (const auto &[name, positions] : configurations_)
            {
                std::map<std::string, U> converted;
                for (const auto &[joint, position] : positions)
                {
                    converted[joint] = detail::scalarCast<U>(position);
                }
                out.setNamedConfiguration(name, converted);
            }
        }
        return out;
    }

}  // namespace gafro
