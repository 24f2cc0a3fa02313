#include "shellfrag/sim/numerics_text.hpp"

#include <cmath>
#include <string>

#include "shellfrag/core/number_text.hpp"
#include "shellfrag/core/printf_text.hpp"

namespace shellfrag::sim {

// The study's text: the mesh, the convergence orders, the work-precision ladder and the
// stability table.
void write_numerics_text(std::ostream& out, const WorkPrecisionStudy& s, const WorkPrecisionOptions& o) {
  const auto g = [](double x) { return significant(x, 4); };
  out << "mesh: " << s.nodes << " nodes, " << s.springs << " springs; omega_max = " << g(s.omega_power)
      << " rad/s (power iteration), Gershgorin bound " << g(s.omega_gershgorin) << " rad/s\n";
  if (!s.ladder.empty()) {
    out << "ladder: dt_0 = " << g(s.dt0) << " s (omega_max dt_0 = " << g(s.omega_power * s.dt0) << ") x 2^-k, k = 0.."
        << o.levels - 1 << "; positions at t_a = " << g(s.position_time) << " s (first break " << g(s.first_break_time)
        << " s); reference error " << g(s.reference_position_error) << "\n";
    out << "convergence orders (slope of ln error vs ln dt):\n";
    for (const auto& order : s.orders) {
      std::string slopes;
      for (const double slope : order.local_slopes) slopes += (slopes.empty() ? "" : " ") + significant(slope, 3);
      out << printf_text(
          "  %-8s %-17s %8s  (%d levels; local slopes %s)%s\n", order.integrator.c_str(), order.observable.c_str(),
          order.at_floor ? "at floor" : (std::isfinite(order.order) ? significant(order.order, 3).c_str() : "-"),
          order.points, slopes.empty() ? "-" : slopes.c_str(), order.curved ? " curved: not one power law" : "");
    }
    out << "work-precision (error, wall s of the time loop):\n";
    out << printf_text("  %-8s %5s %10s %8s  %-17s %-15s %11s %11s %9s\n", "integr.", "level", "dt", "omega_dt",
                       "observable", "status", "error", "noise", "wall_s");
    for (const auto& p : s.ladder) {
      out << printf_text("  %-8s %5d %10s %8s  %-17s %-15s %11s %11s %9s\n", p.integrator.c_str(), p.level,
                         significant(p.dt, 3).c_str(), significant(p.omega_dt, 3).c_str(), p.observable.c_str(),
                         p.status.c_str(), std::isfinite(p.error) ? significant(p.error, 3).c_str() : "-",
                         std::isfinite(p.noise_floor) ? significant(p.noise_floor, 3).c_str() : "-",
                         significant(p.wall_seconds, 3).c_str());
    }
  }
  out << "stability (breaking off, " << o.stability_steps
      << " steps per try; omega dt with the power-iteration omega_max):\n";
  out << printf_text("  %-8s %8s %11s %11s %11s %10s %10s  %-15s %9s %8s %9s\n", "integr.", "theory", "accepted_dt",
                     "blowup_dt", "omega_dt", "Gersh._dt", "auto_dt", "auto run", "residual", "broken", "fragments");
  for (const auto& r : s.stability) {
    out << printf_text("  %-8s %8s %11s %11s %11s %10s %10s  %-15s %9s %8s %9lld\n", r.integrator.c_str(),
                       significant(r.theory_omega_dt, 4).c_str(), significant(r.accepted_dt, 3).c_str(),
                       std::isfinite(r.blowup_dt) ? significant(r.blowup_dt, 3).c_str() : "none",
                       std::isfinite(r.blowup_omega_dt) ? significant(r.blowup_omega_dt, 4).c_str() : "-",
                       significant(r.theory_omega_dt / s.omega_gershgorin, 3).c_str(),
                       significant(r.auto_dt, 3).c_str(), r.auto_status.c_str(),
                       significant(r.auto_energy_error, 3).c_str(), significant(r.auto_broken_fraction, 3).c_str(),
                       static_cast<long long>(r.auto_fragments));
  }
}

}  // namespace shellfrag::sim
