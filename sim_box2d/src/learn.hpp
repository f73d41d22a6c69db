// The learned model: the DMP forcing-term weights of the hip and the knee.
//
// Two sources: (1) learn here from a demonstration CSV (one gait cycle,
// columns time_s, percent_cycle, hip_deg, knee_deg; '#' lines are comments),
// through libcpg's own teaching and batch regression, so the sim needs no
// Python; (2) read a .cpgmodel file (docs/model_format.md) written by
// `python -m cpg fit`.
#pragma once

#include "cpg/cpg.h"

#include <array>
#include <string>
#include <vector>

namespace cpgsim
{

/// Hip and knee patterns in the human sign convention (flexion +).
struct Model
{
    std::string source;                   ///< where it came from
    std::string learner;                  ///< "batch" (learned here) or the file's value
    double period_s = 0.0;                ///< demonstration period [s]
    double omega_demo = 0.0;              ///< 2 pi / period_s [rad/s]
    double alpha_z = 25.0, beta_z = 6.25; ///< [-]
    cpg_kernel kernel = CPG_KERNEL_VON_MISES;
    int n_basis = 25;                     ///< [-]
    double h = 62.5;                      ///< kernel width [-] or [1/rad^2]
    std::array<double, 2> y_m{};          ///< demo mean per joint type [rad]
    std::array<std::vector<double>, 2> w; ///< 2 n_basis weights per joint type [rad]
    double fit_rms[2] = {0.0,
                         0.0}; ///< DMP reproduction rms vs the Fourier fit (learned here) [rad]
};

/// One demonstration cycle, resampled: samples of one period, time step dt.
struct Demo
{
    double period_s = 0.0;                ///< [s]
    double dt = 0.0;                      ///< [s]
    std::array<std::vector<double>, 2> y; ///< hip, knee over one period [rad]
};

/// Read the CSV, drop the duplicated last sample (phase 100 %), fit n_harm
/// Fourier harmonics per joint and resample at about 1 kHz over one period
/// (an integer number of samples, so dt = period / n). Throws std::runtime_error.
Demo load_demo(const std::string &csv_path, int n_harm = 10, double rate_hz = 1000.0);

/// Learn the model from a demo with libcpg: cpg_dmp_teach over 3 periods with
/// forward-difference velocities, then cpg_lwr_fit_batch on the last period
/// (r = 1), y_m = the demo mean. Throws std::runtime_error.
Model learn_model(const Demo &demo, const std::string &source, int n_basis = 25);

/// Read a .cpgmodel file (version 1). Throws std::runtime_error with the reason.
Model read_model(const std::string &path);

} // namespace cpgsim
