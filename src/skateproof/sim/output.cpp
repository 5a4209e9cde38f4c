#include "skateproof/sim/output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>

#include "skateproof/io/process.hpp"

namespace skateproof {

void write_csv(std::ostream& os, const SimResult& r) {
  os << "t,x,y,theta,eta,v_x,psibar_dot,psibar,x_r,y_r,theta_r,alpha1,alpha2,beta,eta_bar,"
        "eta_bar_dot,theta_bar,phi,psi,gt1,gt2,gt3,zg1,zg2,zg3,zxi1,zxi2,zxi3,u1,u2,beta_dot,"
        "tau_psi,phi_dot,sat_gain,eps1,mu\n";
  os << std::setprecision(12);
  for (const Sample& m : r.samples) {
    os << m.t;
    for (int i = 0; i < kStateDim; ++i) os << ',' << m.s(i);
    os << ',' << m.phi << ',' << m.psi;
    for (int i = 0; i < 3; ++i) os << ',' << m.g_tilde(i);
    for (int i = 0; i < 3; ++i) os << ',' << m.z_g(i);
    for (int i = 0; i < 3; ++i) os << ',' << m.z_xi(i);
    os << ',' << m.u1 << ',' << m.u2 << ',' << m.beta_dot << ',' << m.tau_psi << ',' << m.phi_dot
       << ',' << m.sat_gain << ',' << m.eps1 << ',' << m.mu << '\n';
  }
}

void write_summary(std::ostream& os, const Scenario& sc, const SimResult& r) {
  os << "scenario " << sc.source << ": t in [" << sc.t_start << ", " << r.t_final << "], "
     << (sc.plant == PlantKind::kPhysical ? "physical" : "nominal")
     << " plant, friction k = " << sc.friction_k << ", tau_max = " << sc.control.tau_max << "\n";
  os << "steps " << r.stats.steps << ", rhs evaluations " << r.stats.rhs_evals << ", segments "
     << r.stats.segments << " (chart breakpoints " << r.stats.chart_breaks << ", mode switches "
     << r.stats.mode_switches << ", saturation on/off " << r.stats.sat_on << "/" << r.stats.sat_off
     << "), " << std::setprecision(3) << r.stats.seconds << " s\n";
  os << "phase            max|g~12|  max|g~3|   end|g~12|  end|g~3|\n";
  for (const RefPiece& p : sc.reference.pieces) {
    double m12 = 0, m3 = 0, e12 = 0, e3 = 0;
    bool any = false;
    for (const Sample& s : r.samples) {
      if (s.t < p.t0 || s.t >= p.t1) continue;
      any = true;
      e12 = std::hypot(s.g_tilde(0), s.g_tilde(1));
      e3 = std::fabs(s.g_tilde(2));
      m12 = std::max(m12, e12);
      m3 = std::max(m3, e3);
    }
    if (!any) continue;
    char line[160];
    std::snprintf(line, sizeof line, "[%5.1f, %5.1f)  %9.4f  %9.4f  %9.4f  %9.4f\n", p.t0, p.t1,
                  m12, m3, e12, e3);
    os << line;
  }
  double mpsi = 0, mphi = 0, mtau = 0, mphid = 0;
  for (const Sample& s : r.samples) {
    mpsi = std::max(mpsi, std::fabs(s.psi));
    mphi = std::max(mphi, std::fabs(s.phi));
    mtau = std::max(mtau, std::fabs(s.tau_psi));
    mphid = std::max(mphid, std::fabs(s.phi_dot));
  }
  os << std::setprecision(4) << "max|psi| " << mpsi << " rad, max|phi| " << mphi
     << " rad, max|tau_psi| " << mtau << " N m, max|phi_dot| " << mphid
     << " rad/s (over the samples, period " << sc.sample << " s)\n";
}

bool write_plots(const std::string& dir, const std::string& title) {
  struct Fig {
    const char* name;
    const char* xlabel;
    const char* ylabel;
    const char* plot;
  };
  const Fig figs[] = {
      {"fig2_reference", "x_r (m)", "y_r (m)",
       "plot 'timeseries.csv' using 9:10 with lines lc rgb 'black' title 'reference frame'"},
      {"fig_a_trajectory", "x (m)", "y (m)",
       "plot 'timeseries.csv' using 2:3 with lines lc rgb 'blue' title 'skateboard', "
       "'' using 9:10 with lines dt 3 lc rgb 'black' title 'reference'"},
      {"fig_b_pose_errors", "t (s)", "pose error",
       "plot 'timeseries.csv' using 1:20 with lines title 'g~_1 (m)', '' using 1:21 with lines "
       "title 'g~_2 (m)', '' using 1:22 with lines title 'g~_3 (rad)'"},
      {"fig_c_angles", "t (s)", "angle (rad)",
       "plot 'timeseries.csv' using 1:19 with lines title 'psi', '' using 1:18 with lines "
       "title 'phi'"},
      {"fig_d_torque", "t (s)", "tau_psi (N m)",
       "plot 'timeseries.csv' using 1:32 with lines lc rgb 'blue' notitle"},
      {"fig_e_phi_dot", "t (s)", "phi dot (rad/s)",
       "plot 'timeseries.csv' using 1:33 with lines lc rgb 'blue' notitle"},
  };
  const std::string script = dir + "/plots.gp";
  {
    std::ofstream gp(script);
    gp << "# gnuplot script written by skateproof simulate; run from this folder.\n"
       << "set datafile separator ','\nset key autotitle columnhead\nset grid\nset termoption "
          "noenhanced\n";
    for (const Fig& f : figs) {
      for (const char* term : {"pngcairo size 900,600", "svg size 900,600"}) {
        const bool png = term[0] == 'p';
        gp << "set terminal " << term << "\nset output '" << f.name << (png ? ".png" : ".svg")
           << "'\nset title '" << title << "' noenhanced\nset xlabel '" << f.xlabel
           << "'\nset ylabel '" << f.ylabel << "'\n";
        if (f.name[3] == '2' || f.name[4] == 'a')
          gp << "set size ratio -1\n";
        else
          gp << "set size noratio\n";
        gp << f.plot << "\nunset output\n";
      }
    }
  }
  return io::run_gnuplot(dir, "plots.gp");
}

}  // namespace skateproof
