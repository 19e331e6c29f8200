// The tool phase of the step: the contact of each of the tool's candidate discs with the tool.
// Each thread takes the candidates among its own discs (Simulation::firstDiscOf), so the
// discs near the tool keep their cache lines on the core that moves them; thread 0 doing them
// all cost the thread holding the chip 2-4x more per disc in its drift and gather, its lines
// fetched back from thread 0's core each step. Each candidate's terms are kept, and the
// tool's sums (force, work, dissipation, contour) are added in candidate order after the
// force barrier, by the thread holding most candidates: the same sums for any thread count.
#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/laws/contact_laws.h"
#include "engine/integrator/simulation.h"

namespace chipdem {

// The candidates' outputs for this list (the gather reads the forces, sumToolTerms the rest).
void Simulation::sizeToolTerms() {
  ToolState& tool = w_.tool;
  const std::size_t nc = tool.candidates.size();
  for (auto* v : {&tool.candidate_fx, &tool.candidate_fy, &tool.candidate_torque, &tool_terms_.work,
                  &tool_terms_.damping, &tool_terms_.friction, &tool_terms_.contour_s,
                  &tool_terms_.normal_force, &tool_terms_.tangential_force})
    v->resize(nc);
  tool.candidate_touching.resize(nc);
  tool_terms_.excess.resize(nc);
  if (disc_stress_) {
    tool.candidate_lever_x.resize(nc);
    tool.candidate_lever_y.resize(nc);
  }
}

// Thread t's candidates: those whose disc lies in [firstDiscOf(t), firstDiscOf(t + 1)).
void Simulation::toolCandidateChunk(int t, int threads, long& lo, long& hi) const {
  const std::vector<std::int32_t>& cand = w_.tool.candidates;
  const long n = static_cast<long>(cand.size());
  const auto discAt = [&cand](long c) { return cand[c]; };  // ascending
  lo = firstPositionOf(t, threads, n, discAt);
  hi = std::max(lo, firstPositionOf(t + 1, threads, n, discAt));
}

void Simulation::toolChunk(int t, int threads) {
  if (!w_.tool.shape || w_.tool.candidates.empty()) return;
  long lo, hi;
  toolCandidateChunk(t, threads, lo, hi);
  withContactLaw(contact_law_, [&](auto law) {
    for (long ci = lo; ci < hi; ++ci) toolContact<decltype(law)>(static_cast<std::size_t>(ci));
  });
}

// The thread with the most candidates (the first of equals) adds the tool's sums: the terms
// it reads are mostly its own, still in its core's cache, and the others need not wait.
int Simulation::toolSummingThread(int threads) const {
  int best = 0;
  long most = -1;
  for (int t = 0; t < threads; ++t) {
    long lo, hi;
    toolCandidateChunk(t, threads, lo, hi);
    if (hi - lo > most) {
      most = hi - lo;
      best = t;
    }
  }
  return best;
}

// Candidate ci's contact with the tool under the contact law Law (the tool's faces flat:
// R* = r): its force, torque and lever for the gather, and its terms of the tool's sums.
template <class Law>
void Simulation::toolContact(std::size_t ci) {
  ToolState& tool = w_.tool;
  const ParticleArrays& p = w_.particles;
  const ContactParams& law = tool.contact;
  const double dt = params_.time_step;
  const std::int32_t i = tool.candidates[ci];
  const Vec2 local = Vec2(p.x[i], p.y[i]) - tool.position;
  const ToolProximity prox = tool.shape->proximity(local);
  const double overlap = p.radius[i] - prox.distance;
  ToolTerms& terms = tool_terms_;
  if (overlap <= 0) {
    tool.candidate_touching[ci] = 0;
    // The spring's stored energy is lost to friction when the contact opens.
    terms.friction[ci] = Law::springEnergy(tool.spring[i], law);
    tool.spring[i] = 0;
    return;
  }
  terms.excess[ci] = overlap - params_.max_overlap_fraction * p.radius[i];
  const Vec2 nrm = prox.normal, tan = perp(nrm);
  const double arm = p.radius[i] - overlap;  // contact point on the tool's surface
  const Vec2 v_rel = Vec2(p.vx[i], p.vy[i]) - p.omega[i] * arm * tan - tool.velocity;
  const NormalContact contact{overlap, -v_rel.dot(nrm), Law::dashpot(false, p.mass[i], law), 1 / p.radius[i]};
  const ContactForces forces = Law::evaluate(false, contact, tool.spring[i], v_rel.dot(tan), dt, law);
  const NormalResult& fn = forces.normal;
  const TangentialResult& ft = forces.tangential;
  tool.spring[i] = ft.spring;
  const Vec2 f = fn.force * nrm + ft.force * tan;
  tool.candidate_touching[ci] = 1;  // added to the disc's force by the gather
  tool.candidate_fx[ci] = f.x();
  tool.candidate_fy[ci] = f.y();
  tool.candidate_torque[ci] = -arm * ft.force;
  if (disc_stress_) {
    tool.candidate_lever_x[ci] = -arm * nrm.x();
    tool.candidate_lever_y[ci] = -arm * nrm.y();
  }
  terms.work[ci] = f.dot(tool.velocity) * dt;
  terms.damping[ci] = fn.damping_power * dt;
  terms.friction[ci] = ft.friction_work;
  terms.contour_s[ci] = prox.on_contour ? prox.contour_s : std::numeric_limits<double>::quiet_NaN();
  terms.normal_force[ci] = fn.force;
  terms.tangential_force[ci] = ft.force;
}

// After the force barrier, on one thread: the tool's force, work, dissipation and contour, in
// candidate order, so the same sums for any thread count.
void Simulation::sumToolTerms() {
  ToolState& tool = w_.tool;
  tool.force_on_tool = Vec2::Zero();
  tool_overlap_excess_ = 0;
  if (!tool.shape) return;
  const ToolTerms& terms = tool_terms_;
  const double dt = params_.time_step;
  double excess = 0;
  for (std::size_t ci = 0; ci < tool.candidates.size(); ++ci) {
    state_.tool_friction_dissipated += terms.friction[ci];
    if (!tool.candidate_touching[ci]) continue;
    excess = std::max(excess, terms.excess[ci]);
    tool.force_on_tool -= Vec2(tool.candidate_fx[ci], tool.candidate_fy[ci]);
    state_.tool_work += terms.work[ci];
    state_.tool_damping_dissipated += terms.damping[ci];
    if (!std::isnan(terms.contour_s[ci]))
      tool.contour.add(terms.contour_s[ci], terms.normal_force[ci], terms.tangential_force[ci],
                       terms.friction[ci], dt);
  }
  tool_overlap_excess_ = excess;
}

}  // namespace chipdem
