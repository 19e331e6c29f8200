#include "engine/run/force_sampler.h"

#include <sstream>

#include "engine/integrator/diagnostics.h"
#include "engine/io/checkpoint.h"

namespace chipdem {

ForceSampler::ForceSampler(const RunContext& run, long sample_steps)
    : RunObserver(Trigger{sample_steps}), run_(run) {}

void ForceSampler::eachStep() {
  const Vec2& force_on_tool = run_.world().tool.force_on_tool;
  acc_.F_c += -force_on_tool.x();  // opposing the tool's motion (+x)
  acc_.F_t += force_on_tool.y();   // pushing the tool away from the machined surface
  ++acc_.steps;
}

void ForceSampler::sample(bool check) {
  const double thickness = run_.geometry().thickness;
  last_F_c_ = acc_.F_c / acc_.steps / thickness * 1e-3;
  last_F_t_ = acc_.F_t / acc_.steps / thickness * 1e-3;
  acc_ = {};
  const double cut_mm = run_.cutLength() * 1e3;
  const EnergySnapshot e = run_.sim.energy();
  balance_error_ = e.balanceError(0.0);
  series_.cut_length_mm.push_back(cut_mm);
  series_.F_c.push_back(last_F_c_);
  series_.F_t.push_back(last_F_t_);
  run_.writer.addSample({run_.sim.time(), cut_mm, last_F_c_, last_F_t_, run_.world().tool.position, e,
                         balance_error_});
  if (check) checkEnergyBalance(cut_mm, e);
}

// The balance is meaningful once the tool has done work on the specimen.
void ForceSampler::checkEnergyBalance(double cut_mm, const EnergySnapshot& e) const {
  const double per_mm = 1e-3 / run_.geometry().thickness;
  const double limit = run_.scene.numerics.max_energy_balance_error;
  const bool engaged = cut_mm * 1e-3 > 2 * run_.geometry().disc_diameter && e.tool_work * per_mm > 0;
  if (!engaged || !(balance_error_ > limit)) return;
  std::ostringstream s;
  s << "energy balance error " << balance_error_ << " exceeds numerics.max_energy_balance_error = " << limit
    << " (tool work " << e.tool_work * per_mm << " J/mm, stored " << e.stored() * per_mm << ", dissipated "
    << e.dissipated() * per_mm << ")";
  throw SimulationError(run_.sim.steps(), -1, s.str());
}

void ForceSampler::save(RunLoopState& l) const {
  l.acc_F_c = acc_.F_c;
  l.acc_F_t = acc_.F_t;
  l.acc_steps = acc_.steps;
  l.last_F_c = last_F_c_;
  l.last_F_t = last_F_t_;
  l.balance_error = balance_error_;
  l.series_cut_length_mm = series_.cut_length_mm;
  l.series_F_c = series_.F_c;
  l.series_F_t = series_.F_t;
}

void ForceSampler::restore(RunLoopState& l) {
  series_.cut_length_mm = std::move(l.series_cut_length_mm);
  series_.F_c = std::move(l.series_F_c);
  series_.F_t = std::move(l.series_F_t);
  acc_ = {l.acc_F_c, l.acc_F_t, l.acc_steps};
  last_F_c_ = l.last_F_c;
  last_F_t_ = l.last_F_t;
  balance_error_ = l.balance_error;
}

}  // namespace chipdem
