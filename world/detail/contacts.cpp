// The contact pass: ODE's broad phase, the near callback that turns touching
// geoms into soft Coulomb contacts, the contact log, and the guard that lets
// physics.free_motion skip skip passes that provably find nothing.
#include <algorithm>
#include <cmath>
#include <limits>

#include "world/detail/ode_util.h"
#include "world/detail/world_impl.h"

namespace skillseq::world {

using namespace detail;

namespace {
// The free-motion guard needs the bound below each gap by this much [m]:
// round-off in the placement and in ODE's AABBs.
constexpr double kGuardMargin = 1e-6;
}  // namespace

void World::Impl::collide(dGeomID a, dGeomID b) {
  dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
  if (!ba && !bb) return;
  if (ba == bb) return;
  if (ba && bb && dAreConnectedExcluding(ba, bb, dJointTypeContact)) return;
  const int pa = geoms[static_cast<std::size_t>(reinterpret_cast<std::intptr_t>(dGeomGetData(a)))].second;
  const int pb = geoms[static_cast<std::size_t>(reinterpret_cast<std::intptr_t>(dGeomGetData(b)))].second;
  // Robot self-contact is the planner's business, and a drawer rides its slider.
  if (isRobot(pa) && isRobot(pb)) return;
  const auto pair = std::minmax(pa, pb);
  const Part& first = parts[static_cast<std::size_t>(pair.first)];
  const Part& second = parts[static_cast<std::size_t>(pair.second)];
  if (first.kind == PartKind::kCabinet && first.object == second.object &&
      (second.kind == PartKind::kDrawer || second.kind == PartKind::kHandle))
    return;
  const int n = dCollide(a, b, config.contact.max_contacts, &contact_buffer[0].geom,
                         sizeof(dContact));
  if (n <= 0) return;
  const bool grip = (isGripper(pa) && (isBlock(pb) || isHandle(pb))) ||
                    (isGripper(pb) && (isBlock(pa) || isHandle(pa)));
  double depth = 0.0;
  for (int i = 0; i < n; ++i) {
    dContact& ct = contact_buffer[static_cast<std::size_t>(i)];
    ct.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    ct.surface.mu = grip ? config.contact.mu_gripper : config.contact.mu_default;
    ct.surface.soft_erp = soft_erp;
    ct.surface.soft_cfm = soft_cfm;
    depth = std::max(depth, ct.geom.depth);
    dJointAttach(dJointCreateContact(world, contact_group, &ct), ba, bb);
  }
  pass_depths.push_back({pair, depth});
  logContact(pair, depth);
}

void World::Impl::logContact(const std::pair<int, int>& pair, double depth) {
  ContactRecord& rec = log[pair];
  if (rec.steps == 0 || rec.last_step != step_count) {
    if (rec.steps == 0) rec.first_step = step_count;
    rec.a = pair.first;
    rec.b = pair.second;
    ++rec.steps;
    rec.last_step = step_count;
  }
  rec.max_depth = std::max(rec.max_depth, depth);
}

void World::Impl::nearCallback(void* data, dGeomID a, dGeomID b) {
  static_cast<Impl*>(data)->collide(a, b);
}

// The contact pass: every pair ODE's broad phase reports, sorted, with the
// deepest contact of each part pair.
void World::Impl::collisionPass() {
  pass_depths.clear();
  dSpaceCollide(space, this, &nearCallback);
  std::sort(pass_depths.begin(), pass_depths.end());
  touching.clear();
  touching_depth.clear();
  for (const auto& [pair, depth] : pass_depths) {
    if (!touching.empty() && touching.back() == pair) {
      touching_depth.back() = std::max(touching_depth.back(), depth);
      continue;
    }
    touching.push_back(pair);
    touching_depth.push_back(depth);
  }
}

// Whether the arm must be dynamic on this step: a robot part touches
// something, other than the fingers holding a block that touches nothing
// else (carrying it in the air). Contacts with the world, a drawer or a
// block on a support need the motors' force limits and stalls.
bool World::Impl::armNeedsDynamics() const {
  // Allocation-free (every contact step asks): a held block is looked up
  // among the scene-scene pairs, of which there are a handful.
  const auto supported = [&](int block) {
    for (const auto& [a, b] : touching)
      if (!isRobot(a) && !isRobot(b) && (a == block || b == block)) return true;
    return false;
  };
  for (const auto& [a, b] : touching) {
    const bool ra = isRobot(a), rb = isRobot(b);
    if (ra == rb) continue;
    const int link = ra ? a : b, other = ra ? b : a;
    if (!isGripper(link) || !isBlock(other)) return true;
  }
  for (const auto& [a, b] : touching) {
    const bool ra = isRobot(a), rb = isRobot(b);
    if (ra != rb && supported(ra ? b : a)) return true;
  }
  return false;
}

// Whether this step is free (see free_motion), after its contact pass.
bool World::Impl::freeEligible() const {
  if (free_motion == FreeMotion::kDynamic || arm_mode == ArmMode::kDynamic) return false;
  if (grasp_joint) return false;
  for (dBodyID b : block_bodies)
    if (dBodyIsEnabled(b)) return false;
  for (dBodyID d : drawer_bodies)
    if (dBodyIsEnabled(d)) return false;
  for (const auto& [a, b] : touching)
    if (isRobot(a) || isRobot(b)) return false;
  return true;
}

// Gaps from every robot body's geoms to the scene's, at the placed posture
// (AABBs fresh from this step's contact pass).
void World::Impl::setGuard() {
  guard_gap.assign(bodies.size(), std::numeric_limits<double>::infinity());
  std::vector<std::array<dReal, 6>> scene_boxes;
  for (const auto& [g, part] : geoms) {
    if (isRobot(part)) continue;
    std::array<dReal, 6> box{};
    dGeomGetAABB(g, box.data());
    scene_boxes.push_back(box);
  }
  for (std::size_t i = 0; i < geoms.size(); ++i) {
    const int b = geom_body[i];
    if (b < 0) continue;
    dReal box[6];
    dGeomGetAABB(geoms[i].first, box);
    double& gap = guard_gap[static_cast<std::size_t>(b)];
    for (const auto& other : scene_boxes) gap = std::min(gap, aabbGap(box, other.data()));
  }
  guard_q = q_now;
  guard_f = finger_now;
  guard_valid = true;
}

bool World::Impl::guardHolds() const {
  if (!guard_valid) return false;
  const Vector7d dq = (q_now - guard_q).cwiseAbs();
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const double ds = static_cast<int>(b) == finger_body[0]   ? std::abs(finger_now[0] - guard_f[0])
                      : static_cast<int>(b) == finger_body[1] ? std::abs(finger_now[1] - guard_f[1])
                                                              : 0.0;
    if (motion_bound.displacement(b, dq, ds) + kGuardMargin >= guard_gap[b]) return false;
  }
  return true;
}

}  // namespace skillseq::world
