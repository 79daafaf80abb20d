#include "polyform/formation/formation_law.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "polyform/formation/barrier.hpp"
#include "polyform/formation/obstacle_term.hpp"
#include "polyform/formation/polygon.hpp"
#include "polyform/formation/sigma.hpp"

namespace polyform {
namespace {
// Closer than this to q_c the ring term's direction e_i is undefined: its force term is zero.
constexpr double kRingCentreRadius = 1e-9;  // m
// Verlet skin, as a fraction of the sensing range r: at the swarms' speeds (at most 1-3 m/s)
// the grid is searched about every 100 steps, and there are (1.2)^2 = 1.44 times as many
// candidates as neighbours at uniform density to filter each step.
constexpr double kSkinPerRange = 0.2;
// pair_flags_: within range at this step; within the barrier's reach only.
constexpr char kNeighbour = 1;
constexpr char kReach = 4;

// The barrier's force on a pair at ||q_ij|| = norm: f of the gap less the distance needed to stop
// the closing speed -(p_j - p_i) . q_ij / ||q_ij||, the same seen from either agent (barrier.hpp).
double barrier_force(const Barrier& barrier, const Eigen::Vector2d& q_ij, double norm, const Eigen::Vector2d& p_i,
                     const Eigen::Vector2d& p_j, double braking) {
  const double closing = braking > 0.0 && norm > 0.0 ? -(p_j - p_i).dot(q_ij) / norm : 0.0;
  return barrier.force(Barrier::braking_gap(norm, closing, braking));
}

// Where the candidates are searched: the sensing range, or the barrier's reach beyond it.
double search_range(const LawParams& p, double r_m) {
  const bool barrier = p.barrier_range > 0.0 && p.k_barrier > 0.0;
  return barrier ? std::max(r_m, p.barrier_reach) : r_m;
}
}  // namespace

FormationLaw::FormationLaw(const LawParams& params)
    : params_(params),
      potentials_(params),
      verlet_(kSkinPerRange * potentials_.distances().r_m),
      search_range_(search_range(params_, potentials_.distances().r_m)) {
  if (params_.gamma == LawParams::Gamma::Ring) {
    if (!(params_.side > 0.0)) throw std::invalid_argument("law: gamma \"ring\" needs side > 0 (m)");
    if (!(params_.k_c1 > 0.0)) throw std::invalid_argument("law: gamma \"ring\" needs k_c1 > 0");
  }
}

void FormationLaw::copy_positions(std::span<const Agent> agents) {
  positions_.resize(agents.size());
  for (std::size_t i = 0; i < agents.size(); ++i) positions_[i] = agents[i].q;
}

void FormationLaw::update_neighbours(std::span<const Agent> agents) {
  copy_positions(agents);
  verlet_.update(positions_, potentials_.distances().r_m, lists_, search_range_);
}

void FormationLaw::pair_candidates() {
  // Number the candidate pairs in the order compute_terms meets them (agent i, then its
  // candidates j > i ascending), and give both entries (i, j) and (j, i) the pair's number:
  // list j holds its candidates below j in ascending order, and they come here in that order.
  const NeighbourLists& candidates = verlet_.candidates();
  const std::size_t n = candidates.offset.size() - 1;
  candidate_pair_.resize(candidates.index.size());
  first_above_.resize(n);
  cursor_.assign(candidates.offset.begin(), candidates.offset.end() - 1);
  int pairs = 0;
  for (std::size_t i = 0; i < n; ++i) {
    int e = cursor_[i];  // past the entries below i, numbered at their agents' turns
    first_above_[i] = e;
    for (; e < candidates.offset[i + 1]; ++e) {
      candidate_pair_[e] = pairs;
      candidate_pair_[cursor_[candidates.index[e]]++] = pairs;
      ++pairs;
    }
  }
  pair_count_ = static_cast<std::size_t>(pairs);
  paired_search_ = verlet_.searches();
}

Eigen::Vector2d FormationLaw::n_ij(const Eigen::Vector2d& q_ij) const {
  const double norm2 = q_ij.squaredNorm();
  return n_ij(q_ij, norm2, std::sqrt(norm2));  // sqrt(squaredNorm()) is Eigen's norm()
}

Eigen::Vector2d FormationLaw::n_ij(const Eigen::Vector2d& q_ij, double norm2, double norm) const {
  // sigma_grad(q_ij, eps) with ||q_ij||^2 known; or the unit vector.
  if (params_.n_ij == LawParams::PairDirection::SigmaGradient) return q_ij / std::sqrt(1.0 + params_.epsilon * norm2);
  return norm > 0.0 ? Eigen::Vector2d(q_ij / norm) : Eigen::Vector2d::Zero();
}

Eigen::Vector2d FormationLaw::pair_gradient(const Eigen::Vector2d& q_ij) const {
  return pair_gradient(q_ij, sigma_norm(q_ij, params_.epsilon));
}

Eigen::Vector2d FormationLaw::pair_gradient(const Eigen::Vector2d& q_ij, double z) const {
  return potentials_.phi_alpha(z) * n_ij(q_ij);
}

double FormationLaw::outward_force(int n, double radius) const {
  const std::vector<Agent> polygon = regular_polygon(n, radius);
  const double r_m = potentials_.distances().r_m;
  // The barrier too, where it reaches the ring (barrier_range above the side), so the N-gon stays exact.
  const Barrier barrier(params_.barrier_range, params_.k_barrier);
  Eigen::Vector2d gradient = Eigen::Vector2d::Zero();
  double barrier_out = 0.0;
  for (int j = 1; j < n; ++j) {
    const Eigen::Vector2d q_ij = polygon[j].q - polygon[0].q;
    if (q_ij.squaredNorm() < r_m * r_m) gradient += pair_gradient(q_ij);  // the neighbour search's test
    if (const double f = barrier.force(q_ij.norm()); f > 0.0) barrier_out -= f * q_ij.normalized().x();
  }
  return params_.k_f1 * gradient.x() + barrier_out;  // vertex 0 is at (R, 0): its outward direction is +x
}

const RingReference& FormationLaw::ring_reference(int n) {
  auto it = rings_.find(n);
  if (it != rings_.end()) return it->second;
  RingReference ring;
  ring.n = n;
  if (n >= 2) {
    ring.R = polygon_radius(n, params_.side);
    ring.F_out = outward_force(n, ring.R);
    // Radial balance on a vertex: F_out - k_c1 (R - R_ref) = 0.
    ring.R_ref = ring.R - ring.F_out / params_.k_c1;
  }
  return rings_.emplace(n, ring).first->second;
}

void FormationLaw::compute(std::span<const Agent> agents, const CentreState& centre, std::span<const Circle> obstacles,
                           std::vector<Eigen::Vector2d>& u) {
  compute_terms(agents, centre, obstacles, terms_);
  u.resize(agents.size());
  for (std::size_t i = 0; i < agents.size(); ++i) u[i] = terms_.u_alpha[i] + terms_.u_beta[i] + terms_.u_gamma[i];
}

void FormationLaw::compute_terms(std::span<const Agent> agents, const CentreState& centre,
                                 std::span<const Circle> obstacles, FormationTerms& terms) {
  const std::size_t n = agents.size();
  terms.u_alpha.assign(n, Eigen::Vector2d::Zero());
  terms.u_beta.assign(n, Eigen::Vector2d::Zero());
  terms.u_gamma.assign(n, Eigen::Vector2d::Zero());
  copy_positions(agents);
  // Verlet candidates (a superset of the neighbours, refreshed by the grid only when needed);
  // each candidate pair's terms are computed once and used by both agents: phi_alpha, n_ij, the
  // barrier and a_ij are symmetric in (i, j) and their vectors change sign exactly, so agent i's
  // sums, taken over its neighbours in ascending order, are the same numbers as computing every
  // entry of find_neighbours' lists afresh.
  verlet_.refresh(positions_, search_range_);
  if (verlet_.searches() != paired_search_) pair_candidates();
  pair_distances(agents);
  pair_bumps();
  pair_terms(agents);
  list_neighbours();
  // u_alpha_i: the barrier's forces subtracted first, then (12) added, in this order (to the bit).
  add_barrier(terms.u_alpha);
  add_u_alpha(agents, terms.u_alpha);
  set_u_beta(agents, obstacles, terms.u_beta);
  set_u_gamma(agents, centre, obstacles, terms.u_gamma);
}

// q_ij = q_j - q_i, ||q_ij||, z = ||q_ij||_sigma (5) and the flags of each candidate pair, i < j
void FormationLaw::pair_distances(std::span<const Agent> agents) {
  const NeighbourLists& candidates = verlet_.candidates();
  const double range2 = potentials_.distances().r_m * potentials_.distances().r_m;
  const double reach2 = search_range_ * search_range_;  // range2 unless the barrier looks further
  pair_q_.resize(pair_count_);
  pair_norm2_.resize(pair_count_);
  pair_norm_.resize(pair_count_);
  pair_z_.resize(pair_count_);
  pair_bump_.resize(pair_count_);
  pair_gradient_.resize(pair_count_);
  pair_flags_.resize(pair_count_);
  pair_a_.resize(pair_count_);
  for (std::size_t i = 0; i < agents.size(); ++i) {
    for (int e = first_above_[i]; e < candidates.offset[i + 1]; ++e) {
      const int k = candidate_pair_[e];
      const Eigen::Vector2d q_ij = agents[candidates.index[e]].q - agents[i].q;
      const double norm2 = q_ij.squaredNorm();
      pair_flags_[k] = norm2 < range2 ? kNeighbour : (norm2 < reach2 ? kReach : 0);  // find_neighbours' test
      pair_q_[k] = q_ij;
      pair_norm2_[k] = norm2;
      const double norm = std::sqrt(norm2);  // q_ij.norm()
      pair_norm_[k] = norm;
      pair_z_[k] = sigma_norm(norm, params_.epsilon);
    }
  }
}

// rho_h(z / r_alpha) of each neighbour pair   (7)
void FormationLaw::pair_bumps() {
  // All the cosines in a row: libm's cos is half the law's time, and a loop of nothing else keeps it busy.
  for (std::size_t k = 0; k < pair_count_; ++k) {
    if ((pair_flags_[k] & kNeighbour) != 0) pair_bump_[k] = potentials_.bump_alpha(pair_z_[k]);
  }
}

// Each pair's phi_alpha(z) n_ij (13) and a_ij (1), and its barrier's f q_ij / ||q_ij|| where f > 0
void FormationLaw::pair_terms(std::span<const Agent> agents) {
  const NeighbourLists& candidates = verlet_.candidates();
  const Barrier barrier(params_.barrier_range, params_.k_barrier);
  const bool complete = params_.adjacency == LawParams::Adjacency::Complete;
  barriers_.clear();
  for (std::size_t i = 0; i < agents.size(); ++i) {
    for (int e = first_above_[i]; e < candidates.offset[i + 1]; ++e) {
      const auto k = static_cast<std::size_t>(candidate_pair_[e]);
      if (pair_flags_[k] == 0) continue;  // neither a neighbour nor within the barrier's reach
      if ((pair_flags_[k] & kNeighbour) != 0) {
        const double z = pair_z_[k];
        // pair_gradient(q_ij, z), with ||q_ij||^2 and the bump known.
        pair_gradient_[k] = potentials_.phi_alpha(z, pair_bump_[k]) * n_ij(pair_q_[k], pair_norm2_[k], pair_norm_[k]);
        pair_a_[k] = complete ? 0.0 : potentials_.a_ij(z, pair_bump_[k]);
      }
      if (!barrier.on()) continue;
      const int j = candidates.index[e];
      const double norm = pair_norm_[k];
      if (const double f = barrier_force(barrier, pair_q_[k], norm, agents[i].p, agents[j].p, params_.barrier_braking);
          f > 0.0) {
        const Eigen::Vector2d& q_ij = pair_q_[k];
        barriers_.push_back({static_cast<int>(i), j, f * (pair_norm2_[k] > 0.0 ? Eigen::Vector2d(q_ij / norm) : q_ij)});
      }
    }
  }
}

// The neighbours j of each i, ||q_j - q_i|| < r, in the candidates' order (lists_)
void FormationLaw::list_neighbours() {
  const NeighbourLists& candidates = verlet_.candidates();
  const std::size_t n = candidates.offset.size() - 1;
  lists_.offset.resize(n + 1);
  lists_.index.resize(candidates.index.size());
  neighbour_pair_.resize(candidates.index.size());
  lists_.offset[0] = 0;
  int listed = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (int e = candidates.offset[i]; e < candidates.offset[i + 1]; ++e) {
      const int k = candidate_pair_[e];
      if ((pair_flags_[k] & kNeighbour) == 0) continue;
      lists_.index[listed] = candidates.index[e];
      neighbour_pair_[listed++] = {k, e < first_above_[i]};
    }
    lists_.offset[i + 1] = listed;
  }
  lists_.index.resize(static_cast<std::size_t>(listed));
}

// u_alpha_i -= sum_j f(s_ij) q_ij / ||q_ij||, the collision barrier (barrier.hpp). Pair by pair in
// their numbering's order, which is each agent's candidates' order.
void FormationLaw::add_barrier(std::vector<Eigen::Vector2d>& u_alpha) const {
  for (const PairBarrier& b : barriers_) {
    u_alpha[static_cast<std::size_t>(b.i)] -= b.force;
    u_alpha[static_cast<std::size_t>(b.j)] -= Eigen::Vector2d(-b.force);  // seen from j: -f q_ji / ||q_ji||
  }
}

// u_alpha = k_f1 sum phi_alpha(||q_j - q_i||_s) n_ij + k_f2 sum a_ij (p_j - p_i)   (12)
void FormationLaw::add_u_alpha(std::span<const Agent> agents, std::vector<Eigen::Vector2d>& u_alpha) const {
  const bool complete = params_.adjacency == LawParams::Adjacency::Complete;
  Eigen::Vector2d p_sum = Eigen::Vector2d::Zero();
  if (complete) {
    for (const auto& a : agents) p_sum += a.p;
  }
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const Agent& ai = agents[i];
    Eigen::Vector2d gradient = Eigen::Vector2d::Zero();
    Eigen::Vector2d consensus = Eigen::Vector2d::Zero();
    for (int l = lists_.offset[i]; l < lists_.offset[i + 1]; ++l) {
      const auto [k, below] = neighbour_pair_[l];
      // Below i the pair's terms are those seen from j: -phi n_ji = phi n_ij, exactly.
      gradient += below ? Eigen::Vector2d(-pair_gradient_[k]) : pair_gradient_[k];
      if (!complete) consensus += pair_a_[k] * (agents[lists_.index[l]].p - ai.p);
    }
    if (complete) consensus = p_sum - static_cast<double>(agents.size()) * ai.p;
    u_alpha[i] += params_.k_f1 * gradient + params_.k_f2 * consensus;
  }
}

// u_beta: the obstacles' beta-agents   (26)
void FormationLaw::set_u_beta(std::span<const Agent> agents, std::span<const Circle> obstacles,
                              std::vector<Eigen::Vector2d>& u_beta) const {
  const Barrier barrier(params_.barrier_range, params_.k_barrier);
  for (std::size_t i = 0; i < agents.size(); ++i) {
    u_beta[i] = obstacle_term(agents[i], obstacles, params_, potentials_, barrier);
  }
}

// u_gamma: the pull to q_c, or the ring, or along the route   (14)
void FormationLaw::set_u_gamma(std::span<const Agent> agents, const CentreState& centre,
                               std::span<const Circle> obstacles, std::vector<Eigen::Vector2d>& u_gamma) {
  const bool ring = params_.gamma == LawParams::Gamma::Ring;
  const double R_ref = ring ? ring_reference(static_cast<int>(team_ > 0 ? team_ : agents.size())).R_ref : 0.0;
  const bool around = params_.gamma_route == LawParams::GammaRoute::AroundObstacles && !obstacles.empty();
  // The obstacles are regrouped only when they change (a failure adds one), not every step.
  if (around && !routes_.built_for(obstacles))
    routes_.reset(obstacles, params_.obstacle_margin, params_.route_clearance);
  // Stopped robots alone leave nothing to go around: the printed term, without a route query per agent.
  const bool route = around && !routes_.discs().empty();
  for (std::size_t i = 0; i < agents.size(); ++i) u_gamma[i] = gamma_term(agents[i], centre, R_ref, route);
}

// u_gamma of one agent   (14)
Eigen::Vector2d FormationLaw::gamma_term(const Agent& a, const CentreState& centre, double R_ref, bool route) const {
  const bool ring = params_.gamma == LawParams::Gamma::Ring;
  const Eigen::Vector2d from_centre = a.q - centre.q_c;
  const Eigen::Vector2d damping = -params_.k_c2 * (a.p - centre.p_c);
  // The pull's target: q_c, or the ring's closest point q_c + R_ref e_i. Around the obstacles
  // it keeps its magnitude k_c1 ||target - q_i|| and takes the route's first leg.
  const double rho = from_centre.norm();
  Eigen::Vector2d target = centre.q_c;
  std::optional<Eigen::Vector2d> leg;
  if (route && (!ring || rho >= kRingCentreRadius)) {
    if (ring) target += R_ref / rho * from_centre;
    leg = routes_.first_leg(a.q, target);
  }
  // u_gamma = k_c1 ||target - q_i|| leg - k_c2 (p_i - p_c): (14) along the route
  if (leg) return params_.k_c1 * (target - a.q).norm() * *leg + damping;
  // u_gamma = -k_c1 (q_i - q_c) - k_c2 (p_i - p_c)   (14)
  if (!ring) return -params_.k_c1 * from_centre + damping;
  // u_gamma = -k_c1 (rho_i - R_ref) e_i - k_c2 (p_i - p_c)   (14), ring option
  Eigen::Vector2d u = damping;
  if (rho >= kRingCentreRadius) u -= params_.k_c1 * (rho - R_ref) / rho * from_centre;
  return u;
}

Energy FormationLaw::energy(std::span<const Agent> agents, const CentreState& centre,
                            std::span<const Circle> obstacles) {
  update_neighbours(agents);
  Energy e;
  const double eps = params_.epsilon;
  const bool ring = params_.gamma == LawParams::Gamma::Ring;
  const double R_ref = ring ? ring_reference(static_cast<int>(team_ > 0 ? team_ : agents.size())).R_ref : 0.0;
  const Barrier barrier(params_.barrier_range, params_.k_barrier);
  for (std::size_t i = 0; i < agents.size(); ++i) {
    for (int j : lists_.of(static_cast<int>(i))) {
      if (static_cast<std::size_t>(j) <= i) continue;
      e.V_alpha += potentials_.psi_alpha(sigma_norm(agents[j].q - agents[i].q, eps));
      if (barrier.on()) e.V_barrier += barrier.potential((agents[j].q - agents[i].q).norm());
    }
    add_obstacle_energy(agents[i], obstacles, params_, potentials_, barrier, e);
    if (!ring) {
      e.V_gamma += 0.5 * (agents[i].q - centre.q_c).squaredNorm();  // (17)
    } else {
      const double off_ring = (agents[i].q - centre.q_c).norm() - R_ref;  // (17), ring option
      e.V_gamma += 0.5 * off_ring * off_ring;
    }
    e.kinetic += 0.5 * agents[i].p.squaredNorm();
  }
  e.H = params_.k_f1 * e.V_alpha + params_.k_o1 * e.V_beta + params_.k_c1 * e.V_gamma + e.V_barrier + e.kinetic;
  return e;
}

}  // namespace polyform
