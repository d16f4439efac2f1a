// The robot in ODE: a body per moving URDF link (fixed links merged into
// their parent), hinge and finger slider joints, the joint servos, and the
// kinematic placement used on contact-free steps.
#include <algorithm>
#include <cmath>

#include "world/detail/ode_util.h"
#include "world/detail/world_impl.h"
#include "world/error.h"

namespace skillseq::world {

using namespace detail;

void World::Impl::buildRobot(const Vector7d& q0, double finger0) {
  const auto& links = robot->links();
  const ArmChain& arm = robot->arm();
  link_body.assign(links.size(), -1);
  X_RL.assign(links.size(), Eigen::Isometry3d::Identity());
  for (std::size_t i = 0; i < links.size(); ++i) {
    const Link& link = links[i];
    if (link.parent >= 0 && link.joint_type == JointType::kFixed) {
      link_body[i] = link_body[static_cast<std::size_t>(link.parent)];
      X_RL[i] = X_RL[static_cast<std::size_t>(link.parent)] * link.X_PJ;
    } else if (link.parent >= 0) {
      link_body[i] = static_cast<int>(bodies.size());
      bodies.push_back(Body{nullptr, static_cast<int>(i), Eigen::Vector3d::Zero()});
    }
  }
  // Merge the inertials of each body's links about their common COM.
  const Vector7d zero = Vector7d::Zero();
  const std::vector<Eigen::Isometry3d> X_W0 = robot->linkPoses(zero, 0.0);
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    double mass = 0.0;
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < links.size(); ++i) {
      if (link_body[i] != static_cast<int>(b) || !links[i].inertial) continue;
      mass += links[i].inertial->mass;
      moment += links[i].inertial->mass * (X_RL[i] * links[i].inertial->com);
    }
    if (mass <= 0.0)
      throw Error("robot link '" + links[static_cast<std::size_t>(bodies[b].ref_link)].name +
                  "' moves but carries no mass");
    const Eigen::Vector3d com = moment / mass;
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
    for (std::size_t i = 0; i < links.size(); ++i) {
      if (link_body[i] != static_cast<int>(b) || !links[i].inertial) continue;
      const Inertial& in = *links[i].inertial;
      const Eigen::Matrix3d R = X_RL[i].linear();
      const Eigen::Vector3d d = X_RL[i] * in.com - com;
      inertia += R * in.inertia * R.transpose() +
                 in.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
    }
    Body& body = bodies[b];
    body.com = com;
    body.id = dBodyCreate(world);
    dMass m;
    dMassSetParameters(&m, mass, 0, 0, 0, inertia(0, 0), inertia(1, 1), inertia(2, 2),
                       inertia(0, 1), inertia(0, 2), inertia(1, 2));
    dBodySetMass(body.id, &m);
    const bool finger = body.ref_link == arm.finger_left || body.ref_link == arm.finger_right;
    if (config.physics.arm_gravity_compensation && !finger) dBodySetGravityMode(body.id, 0);
    if (!finger) arm_bodies.push_back(static_cast<int>(b));
    setPose(body.id, X_W0[static_cast<std::size_t>(body.ref_link)] * translation(com.x(), com.y(), com.z()));
  }
  // Geoms of every link, on its body (or static for the fixed base).
  for (std::size_t i = 0; i < links.size(); ++i) {
    const int b = link_body[i];
    for (const Shape& shape : links[i].collisions) {
      if (b < 0) {
        addGeom(shape, nullptr, X_W0[i] * shape.X_LS, static_cast<int>(i));
      } else {
        const Eigen::Vector3d& c = bodies[static_cast<std::size_t>(b)].com;
        addGeom(shape, bodies[static_cast<std::size_t>(b)].id,
                translation(-c.x(), -c.y(), -c.z()) * X_RL[i] * shape.X_LS, static_cast<int>(i));
      }
    }
  }
  // Joints, created at q = 0 so that ODE's joint positions equal the URDF's.
  auto bodyOf = [&](int link) -> dBodyID {
    const int b = link_body[static_cast<std::size_t>(link)];
    return b < 0 ? nullptr : bodies[static_cast<std::size_t>(b)].id;
  };
  for (std::size_t j = 0; j < 7; ++j) {
    const int li = arm.joints[j];
    const Link& link = links[static_cast<std::size_t>(li)];
    const Eigen::Isometry3d& X = X_W0[static_cast<std::size_t>(li)];
    const Eigen::Vector3d axis = X.linear() * link.axis;
    dJointID h = dJointCreateHinge(world, nullptr);
    dJointAttach(h, bodyOf(li), bodyOf(link.parent));
    dJointSetHingeAnchor(h, X.translation().x(), X.translation().y(), X.translation().z());
    dJointSetHingeAxis(h, axis.x(), axis.y(), axis.z());
    dJointSetHingeParam(h, dParamLoStop, link.lower);
    dJointSetHingeParam(h, dParamHiStop, link.upper);
    hinges[j] = h;
  }
  const std::array<int, 2> finger_links{arm.finger_left, arm.finger_right};
  finger_travel = links[static_cast<std::size_t>(arm.finger_left)].upper -
                  links[static_cast<std::size_t>(arm.finger_left)].lower;
  for (std::size_t f = 0; f < 2; ++f) {
    const int li = finger_links[f];
    const Link& link = links[static_cast<std::size_t>(li)];
    // Both sliders measure opening as positive: the right finger's URDF
    // range is mirrored (-travel .. 0), so its ODE axis is flipped.
    const double sign = f == 0 ? 1.0 : -1.0;
    const Eigen::Vector3d axis = sign * (X_W0[static_cast<std::size_t>(li)].linear() * link.axis);
    dJointID s = dJointCreateSlider(world, nullptr);
    dJointAttach(s, bodyOf(li), bodyOf(link.parent));
    dJointSetSliderAxis(s, axis.x(), axis.y(), axis.z());
    dJointSetSliderParam(s, dParamLoStop, 0.0);
    dJointSetSliderParam(s, dParamHiStop, finger_travel);
    fingers[f] = s;
  }
  // Move to the initial posture; joints keep their zero references.
  const std::vector<Eigen::Isometry3d> X_Wq = robot->linkPoses(q0, finger0);
  for (const Body& body : bodies)
    setPose(body.id, X_Wq[static_cast<std::size_t>(body.ref_link)] *
                         translation(body.com.x(), body.com.y(), body.com.z()));
}

// Which body each geom and finger rides on, and the motion bound per body
// (the robot is the same at every reset: the bound is computed once).
void World::Impl::indexRobotBodies() {
  const ArmChain& arm = robot->arm();
  finger_body = {link_body[static_cast<std::size_t>(arm.finger_left)],
                 link_body[static_cast<std::size_t>(arm.finger_right)]};
  geom_body.assign(geoms.size(), -1);
  for (std::size_t i = 0; i < geoms.size(); ++i) {
    const dBodyID body = dGeomGetBody(geoms[i].first);
    if (!body || !isRobot(geoms[i].second)) continue;
    for (std::size_t b = 0; b < bodies.size(); ++b)
      if (bodies[b].id == body) geom_body[i] = static_cast<int>(b);
  }
  if (motion_bound.bodies() == bodies.size()) return;
  std::vector<detail::MotionBound::Body> spec(bodies.size());
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    spec[b].ref_link = bodies[b].ref_link;
    for (std::size_t i = 0; i < link_body.size(); ++i)
      if (link_body[i] == static_cast<int>(b)) spec[b].links.push_back(static_cast<int>(i));
  }
  motion_bound = detail::MotionBound(*robot, spec);
}


void World::Impl::applyArmControls() {
  const auto& links = robot->links();
  const ControlConfig& k = config.control;
  for (std::size_t j = kinematic_links; j < 7; ++j) {  // joint j drives body j
    const Link& link = links[static_cast<std::size_t>(robot->arm().joints[j])];
    const double q = q_now[static_cast<Eigen::Index>(j)];
    const double qd = dJointGetHingeAngleRate(hinges[j]);
    const double v = qd_ref[static_cast<Eigen::Index>(j)] +
                     k.arm_gain * (q_ref[static_cast<Eigen::Index>(j)] - q);
    dJointSetHingeParam(hinges[j], dParamVel, clampAbs(v, link.velocity));
    dJointSetHingeParam(hinges[j], dParamFMax, link.effort);
    if (link.damping > 0.0) dJointAddHingeTorque(hinges[j], -link.damping * qd);
  }
  // Mimic coupling in our code (ODE has none): the left finger servos to the
  // target, the right one servos to the left (pure P; feed-forward chatters).
  const double ql = dJointGetSliderPosition(fingers[0]);
  const double qr = dJointGetSliderPosition(fingers[1]);
  dJointSetSliderParam(fingers[0], dParamVel, clampAbs(k.finger_gain * (finger_ref - ql), k.finger_max_speed));
  dJointSetSliderParam(fingers[0], dParamFMax, k.finger_force);
  dJointSetSliderParam(fingers[1], dParamVel, clampAbs(k.mimic_gain * (ql - qr), k.mimic_max_speed));
  dJointSetSliderParam(fingers[1], dParamFMax, k.mimic_force);
}

void World::Impl::readJoints() {
  for (std::size_t j = 0; j < 7; ++j) q_now[static_cast<Eigen::Index>(j)] = dJointGetHingeAngle(hinges[j]);
}

// The servo law's next joint position, per joint: what a dynamic arm
// tracking the targets would reach without load.
Vector7d World::Impl::servoStep() const {
  const auto& links = robot->links();
  const double h = stepLength();
  Vector7d q_next;
  for (std::size_t j = 0; j < 7; ++j) {
    const Link& link = links[static_cast<std::size_t>(robot->arm().joints[j])];
    const auto i = static_cast<Eigen::Index>(j);
    const double q = q_now[i];
    const double v = clampAbs(qd_ref[i] + config.control.arm_gain * (q_ref[i] - q), link.velocity);
    q_next[i] = std::clamp(q + h * v, link.lower, link.upper);
  }
  return q_next;
}

// Makes the first `count` arm bodies (from the base) kinematic with the
// velocities that carry them onto FK(q_next) in one step (finite rotation:
// the rotation lands exactly), the others dynamic. Velocities, not poses:
// contacts read body velocities.
void World::Impl::setKinematicLinks(std::size_t count) {
  const double h = stepLength();
  const std::vector<Eigen::Isometry3d> X_WL =
      count > 0 ? robot->linkPoses(servoStep(), 0.0) : std::vector<Eigen::Isometry3d>{};
  for (std::size_t i = 0; i < arm_bodies.size(); ++i) {
    const Body& body = bodies[static_cast<std::size_t>(arm_bodies[i])];
    if (i >= count) {
      if (i < kinematic_links) {
        dBodySetDynamic(body.id);  // re-applies the stored mass
        dBodySetFiniteRotationMode(body.id, 0);
      }
      continue;
    }
    const Eigen::Isometry3d X_des =
        X_WL[static_cast<std::size_t>(body.ref_link)] * translation(body.com.x(), body.com.y(), body.com.z());
    const Eigen::Isometry3d X = bodyPose(body.id);
    const Eigen::Vector3d v = (X_des.translation() - X.translation()) / h;
    const Eigen::AngleAxisd turn(X_des.linear() * X.linear().transpose());
    const Eigen::Vector3d w = turn.axis() * (turn.angle() / h);
    if (i >= kinematic_links) {
      dBodySetKinematic(body.id);
      dBodySetFiniteRotationMode(body.id, 1);
      dBodySetFiniteRotationAxis(body.id, 0, 0, 0);
    }
    dBodySetLinearVel(body.id, v.x(), v.y(), v.z());
    dBodySetAngularVel(body.id, w.x(), w.y(), w.z());
  }
  kinematic_links = count;
  if (count == arm_bodies.size()) ++kinematic_steps;
}

// The fingers' servo law (applyArmControls' motors, unloaded): the left one
// toward the target, the right one toward the left.
std::array<double, 2> World::Impl::fingerStep() const {
  const ControlConfig& k = config.control;
  const double h = stepLength();
  const double ql = finger_now[0], qr = finger_now[1];
  const double vl = clampAbs(k.finger_gain * (finger_ref - ql), k.finger_max_speed);
  const double vr = clampAbs(k.mimic_gain * (ql - qr), k.mimic_max_speed);
  return {std::clamp(ql + h * vl, 0.0, finger_travel), std::clamp(qr + h * vr, 0.0, finger_travel)};
}

namespace {
// A kinematic body at X that came from X_old in one step of length h: its
// pose, and the velocities contacts read.
void placeMoving(dBodyID body, const Eigen::Isometry3d& X, const Eigen::Isometry3d& X_old, double h) {
  setPose(body, X);
  const Eigen::Vector3d v = (X.translation() - X_old.translation()) / h;
  const Eigen::AngleAxisd turn(X.linear() * X_old.linear().transpose());
  const Eigen::Vector3d w = turn.axis() * (turn.angle() / h);
  dBodySetLinearVel(body, v.x(), v.y(), v.z());
  dBodySetAngularVel(body, w.x(), w.y(), w.z());
}
}  // namespace

// Puts the robot's bodies on FK of the kinematic state, kinematic, with the
// velocities of the last free step. A pure function of (q_prev, q_now,
// finger_prev, finger_now): placing once or after every step is the same.
void World::Impl::placeBodies() const {
  if (!stale) return;
  stale = false;
  const double h = last_free_h;
  robot->linkPoses(q_now, finger_now[0], -finger_now[1], X_now);
  robot->linkPoses(q_prev, finger_prev[0], -finger_prev[1], X_prev);
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const Body& body = bodies[b];
    const Eigen::Isometry3d X = X_now[static_cast<std::size_t>(body.ref_link)] * translation(body.com.x(), body.com.y(), body.com.z());
    const Eigen::Isometry3d X_old = X_prev[static_cast<std::size_t>(body.ref_link)] * translation(body.com.x(), body.com.y(), body.com.z());
    if (!dBodyIsKinematic(body.id)) {
      dBodySetKinematic(body.id);
      // Arm links as setKinematicLinks leaves them, should a contact step keep them kinematic.
      const bool finger = static_cast<int>(b) == finger_body[0] || static_cast<int>(b) == finger_body[1];
      if (!finger) {
        dBodySetFiniteRotationMode(body.id, 1);
        dBodySetFiniteRotationAxis(body.id, 0, 0, 0);
      }
    }
    placeMoving(body.id, X, X_old, h);
  }
  if (carried >= 0)  // physics.carry rigid: the block rides the hand
    placeMoving(block_bodies[static_cast<std::size_t>(carried)], X_now[static_cast<std::size_t>(hand_link)] * X_HB,
                X_prev[static_cast<std::size_t>(hand_link)] * X_HB, h);
}

Eigen::Isometry3d World::Impl::linkPose(int link) const {
  const int b = link_body[static_cast<std::size_t>(link)];
  if (b < 0) return X_RL[static_cast<std::size_t>(link)];
  const Body& body = bodies[static_cast<std::size_t>(b)];
  return bodyPose(body.id) * translation(-body.com.x(), -body.com.y(), -body.com.z()) *
         X_RL[static_cast<std::size_t>(link)];
}

}  // namespace skillseq::world
