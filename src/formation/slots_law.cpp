#include "polyform/formation/slots_law.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>

#include "polyform/formation/assignment.hpp"
#include "polyform/formation/barrier.hpp"
#include "polyform/formation/obstacle_term.hpp"
#include "polyform/formation/polygon.hpp"

namespace polyform {
namespace {
// Verlet skin as a fraction of the sensing range, as the paper's law keeps its lists.
constexpr double kSkinPerRange = 0.2;
}  // namespace

SlotsLaw::SlotsLaw(const LawParams& params)
    : params_(params), potentials_(params), verlet_(kSkinPerRange * potentials_.distances().r_m) {
  side_ = params_.side > 0.0 ? params_.side : potentials_.distances().d_m;
  if (!(side_ > 0.0)) throw std::invalid_argument("law \"slots\": needs a polygon side > 0 (law.side, or law.d)");
}

Eigen::Vector2d SlotsLaw::slot(int k, int n) const {
  if (n < 2) return Eigen::Vector2d::Zero();
  return regular_polygon(n, polygon_radius(n, side_))[static_cast<std::size_t>(k)].q;
}

void SlotsLaw::context(const LawContext& c) {
  roster_.assign(c.ids.begin(), c.ids.end());
  if (roster_ != assigned_roster_) roster_changed_ = true;
}

void SlotsLaw::assign_if_needed(std::span<const Agent> agents, const CentreState& centre) {
  const int n = static_cast<int>(agents.size());
  if (!roster_changed_ && slot_of_.size() == agents.size()) return;
  slots_.assign(agents.size(), Eigen::Vector2d::Zero());
  if (n >= 2) {
    const std::vector<Agent> polygon = regular_polygon(n, polygon_radius(n, side_));
    for (std::size_t k = 0; k < agents.size(); ++k) slots_[k] = polygon[k].q;
  }
  // The least total distance from the robots to the slots around where the centre point is now.
  cost_.resize(agents.size() * agents.size());
  for (std::size_t i = 0; i < agents.size(); ++i) {
    for (std::size_t k = 0; k < agents.size(); ++k)
      cost_[i * agents.size() + k] = (agents[i].q - centre.q_c - slots_[k]).norm();
  }
  slot_of_ = min_cost_assignment(cost_, n);
  assigned_roster_ = roster_;
  roster_changed_ = false;
  ++assignments_;
}

void SlotsLaw::update_offsets(std::span<const Agent> agents, const CentreState& centre) {
  offsets_.resize(agents.size());
  positions_.resize(agents.size());
  for (std::size_t i = 0; i < agents.size(); ++i) {
    positions_[i] = agents[i].q;
    offsets_[i] = agents[i].q - centre.q_c - slots_[static_cast<std::size_t>(slot_of_[i])];  // e_i
  }
  verlet_.update(positions_, potentials_.distances().r_m, lists_);
}

void SlotsLaw::compute(std::span<const Agent> agents, const CentreState& centre, std::span<const Circle> obstacles,
                       std::vector<Eigen::Vector2d>& u) {
  assign_if_needed(agents, centre);
  update_offsets(agents, centre);
  const LawParams::Slots& k = params_.slots;
  const Barrier barrier(params_.barrier_range, params_.k_barrier);
  const bool around = params_.gamma_route == LawParams::GammaRoute::AroundObstacles && !obstacles.empty();
  if (around && !routes_.built_for(obstacles))
    routes_.reset(obstacles, params_.obstacle_margin, params_.route_clearance);
  const bool route = around && !routes_.discs().empty();
  u.resize(agents.size());
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const Agent& ai = agents[i];
    const Eigen::Vector2d& e_i = offsets_[i];
    Eigen::Vector2d offset_consensus = Eigen::Vector2d::Zero();
    Eigen::Vector2d velocity_consensus = Eigen::Vector2d::Zero();
    Eigen::Vector2d repulsion = Eigen::Vector2d::Zero();
    for (const int j : lists_.of(static_cast<int>(i))) {
      offset_consensus += offsets_[j] - e_i;
      velocity_consensus += agents[j].p - ai.p;
      if (!barrier.on()) continue;
      // The paper's pair barrier, on the gap less the braking distance of the closing speed.
      const Eigen::Vector2d q_ij = agents[j].q - ai.q;
      const double norm = q_ij.norm();
      if (norm <= 0.0) continue;
      const double closing = -(agents[j].p - ai.p).dot(q_ij) / norm;
      if (const double f = barrier.force(Barrier::braking_gap(norm, closing, params_.barrier_braking)); f > 0.0)
        repulsion -= f / norm * q_ij;
    }
    // The pull to the slot, -k_p e_i; around the obstacles, the same magnitude along the route.
    Eigen::Vector2d pull = -k.k_p * e_i;
    if (route) {
      if (const std::optional<Eigen::Vector2d> leg = routes_.first_leg(ai.q, ai.q - e_i))
        pull = k.k_p * e_i.norm() * *leg;
    }
    u[i] = pull - k.k_v * (ai.p - centre.p_c) + k.k_e * offset_consensus + k.k_w * velocity_consensus + repulsion +
           obstacle_term(ai, obstacles, params_, potentials_, barrier);
  }
}

Energy SlotsLaw::energy(std::span<const Agent> agents, const CentreState& centre, std::span<const Circle> obstacles) {
  assign_if_needed(agents, centre);
  update_offsets(agents, centre);
  const Barrier barrier(params_.barrier_range, params_.k_barrier);
  Energy e;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    for (const int j : lists_.of(static_cast<int>(i))) {
      if (static_cast<std::size_t>(j) <= i) continue;
      e.V_alpha += 0.5 * (offsets_[j] - offsets_[i]).squaredNorm();
      if (barrier.on()) e.V_barrier += barrier.potential((agents[j].q - agents[i].q).norm());
    }
    add_obstacle_energy(agents[i], obstacles, params_, potentials_, barrier, e);
    e.V_gamma += 0.5 * offsets_[i].squaredNorm();
    e.kinetic += 0.5 * agents[i].p.squaredNorm();
  }
  const LawParams::Slots& k = params_.slots;
  e.H = k.k_e * e.V_alpha + params_.k_o1 * e.V_beta + k.k_p * e.V_gamma + e.V_barrier + e.kinetic;
  return e;
}

}  // namespace polyform
