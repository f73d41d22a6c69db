// sim_box2d: walk the Box2D biped on the libcpg controller, print the summary.
#include "cpg_sim.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
const char *kDefaultDemo = "data/gait/opensim_subject01_walk_right_cycle.csv";

void usage(FILE *f)
{
    std::fprintf(
        f,
        "usage: sim_box2d [options]\n"
        "Walk the planar 5-link biped (Nakanishi et al. 2004, Table I) in Box2D on the libcpg\n"
        "controller at 1 kHz: stand still, start-up step, CPG with phase reset and frequency\n"
        "adaptation (eqs 18-20). Prints the summary JSON to stdout.\n\n"
        "  --duration S        simulated time [s] (default 20)\n"
        "  --K k               frequency-update gain, eq (19) (default 0.5)\n"
        "  --omega0 w          initial frequency [rad/s] (default 4.78)\n"
        "  --no-adapt          keep omega fixed at omega0\n"
        "  --demo CSV          learn from this demonstration (default %s)\n"
        "  --model FILE        use a learned .cpgmodel (docs/model_format.md) instead\n"
        "  --log FILE.csv      write the per-tick log\n"
        "  --summary FILE.json write the summary JSON (also printed to stdout)\n"
        "  --seed N            0: exact standing posture; N > 0 perturbs it by +-init-noise\n"
        "  --init-noise RAD    posture perturbation for --seed (default 0.02)\n"
        "  --torso locked|free boom holds the torso pitch (default locked) or not\n"
        "  --tau-max NM        torque limit per joint [N m] (default 3)\n"
        "  --actuation motor|torque  joint motors (default) or equal/opposite body torques\n"
        "  --paper             Table II exactly (Kd 0.05, y_m hip 0, Kp knee 6, no phase "
        "coupling);\n"
        "                      the defaults use Kd 0.2, --ym-hip sym, Kp knee 8 and phase coupling "
        "8,\n"
        "                      the set chosen by scripts/param_search.py (--coupling)\n"
        "  --r0 R --ym-hip RAD|sym --ym-knee RAD --kp-hip G --kp-knee G --kd G   CPG/PD\n"
        "                      (defaults 0.7, sym, 0.35, 8, 8, 0.2; sym centres the heel-strike "
        "posture)\n"
        "  --phase-coupling K_C  pull the CPG phase toward the robot's (stance hip) between\n"
        "                      heel strikes, k_c [1/s] (default 8; 0 = off, the paper's reset "
        "only)\n"
        "  --phase-error-max RAD clamp of the coupling's phase error (default 0.5)\n"
        "  --startup S --knee-lift RAD --startup-timeout S   start-up move (0.5, 0.4, 0.5)\n"
        "  --refractory S      ignore heel strikes closer than S to the previous (0.1)\n"
        "  --init-hip RAD --init-knee RAD   standing posture, robot convention (0, 0)\n"
        "  --foot-radius M --friction MU --scale UNITS_PER_M --iterations V,P --dt S\n"
        "  --torso-mass KG --thigh-com M   model ablations (Table I: 1.0; COM 0.1 m from the hip)\n"
        "  --contact rigid|penalty  Box2D rigid foot contact (default) or a spring-damper\n"
        "                      ground: F_n = max(0, k d + c d'), friction -ct v capped at mu F_n\n"
        "  --substeps N        Box2D steps per 1 ms tick (default 0: 1 rigid, 8 penalty)\n"
        "  --contact-k N_PER_M --contact-c NS_PER_M --contact-ct NS_PER_M  penalty ground\n"
        "                      (defaults 2e4, 100, 150)\n"
        "  --quiet             no progress line\n"
        "  --help              this text\n"
        "Exit status: 0 when the walk ran (a fall is a result: \"fell\" in the summary), 1 for an\n"
        "unreadable or malformed file or a controller error, 2 for a bad option or value.\n",
        kDefaultDemo);
}

bool num(const char *s, double *out)
{
    char *end = nullptr;
    *out = std::strtod(s, &end);
    return end != s && *end == '\0';
}
} // namespace

int main(int argc, char **argv)
{
    cpg_sim_config c = cpg_sim_default_config();
    // --paper first, so later options override its values
    for (int i = 1; i < argc; ++i)
        if (std::string(argv[i]) == "--paper")
            c = cpg_sim_paper_config();
    std::string demo = kDefaultDemo, model, log_path, summary_path;
    double duration = 20.0;
    bool quiet = false, demo_given = false;
    for (int i = 1; i < argc; ++i)
    {
        const std::string a = argv[i];
        auto val = [&]() -> const char *
        {
            if (i + 1 >= argc)
            {
                std::fprintf(stderr, "sim_box2d: %s needs a value\n", a.c_str());
                std::exit(2);
            }
            return argv[++i];
        };
        auto dval = [&]()
        {
            const char *s = val();
            double v;
            if (!num(s, &v))
            {
                std::fprintf(stderr, "sim_box2d: %s: not a number: '%s'\n", a.c_str(), s);
                std::exit(2);
            }
            return v;
        };
        if (a == "--help" || a == "-h")
        {
            usage(stdout);
            return 0;
        }
        else if (a == "--duration")
            duration = dval();
        else if (a == "--K")
            c.K = dval();
        else if (a == "--omega0")
            c.omega0 = dval();
        else if (a == "--no-adapt")
            c.adapt = 0;
        else if (a == "--demo")
        {
            demo = val();
            demo_given = true;
        }
        else if (a == "--model")
            model = val();
        else if (a == "--log")
            log_path = val();
        else if (a == "--summary")
            summary_path = val();
        else if (a == "--seed")
        {
            const double v = dval();
            if (v < 0 || v != static_cast<double>(static_cast<unsigned>(v)))
            {
                std::fprintf(stderr, "sim_box2d: --seed needs a non-negative integer\n");
                return 2;
            }
            c.seed = static_cast<unsigned>(v);
        }
        else if (a == "--init-noise")
            c.init_noise = dval();
        else if (a == "--torso")
        {
            const std::string v = val();
            if (v != "locked" && v != "free")
            {
                std::fprintf(stderr, "sim_box2d: --torso locked|free\n");
                return 2;
            }
            c.torso_locked = v == "locked";
        }
        else if (a == "--tau-max")
            c.tau_max = dval();
        else if (a == "--actuation")
        {
            const std::string v = val();
            if (v != "motor" && v != "torque")
            {
                std::fprintf(stderr, "sim_box2d: --actuation motor|torque\n");
                return 2;
            }
            c.actuation = v == "motor" ? CPG_SIM_ACT_MOTOR : CPG_SIM_ACT_TORQUE;
        }
        else if (a == "--r0")
            c.r0 = dval();
        else if (a == "--ym-hip")
        {
            if (i + 1 < argc && std::string(argv[i + 1]) == "sym")
            {
                ++i;
                c.y_m_hip_symmetric = 1;
            }
            else
            {
                c.y_m_hip = dval();
                c.y_m_hip_symmetric = 0;
            }
        }
        else if (a == "--ym-knee")
            c.y_m_knee = dval();
        else if (a == "--kp-hip")
            c.kp_hip = dval();
        else if (a == "--kp-knee")
            c.kp_knee = dval();
        else if (a == "--kd")
            c.kd = dval();
        else if (a == "--phase-coupling")
            c.phase_coupling = dval();
        else if (a == "--phase-error-max")
            c.phase_error_max = dval();
        else if (a == "--startup")
            c.startup_duration = dval();
        else if (a == "--refractory")
            c.refractory_s = dval();
        else if (a == "--knee-lift")
            c.startup_knee_lift = dval();
        else if (a == "--startup-timeout")
            c.startup_timeout = dval();
        else if (a == "--init-hip")
            c.init_hip = dval();
        else if (a == "--init-knee")
            c.init_knee = dval();
        else if (a == "--foot-radius")
            c.foot_radius = dval();
        else if (a == "--torso-mass")
            c.torso_mass = dval();
        else if (a == "--thigh-com")
            c.thigh_com = dval();
        else if (a == "--friction")
            c.friction = dval();
        else if (a == "--scale")
            c.scale = dval();
        else if (a == "--dt")
            c.dt = dval();
        else if (a == "--fall-height")
            c.fall_hip_height = dval();
        else if (a == "--iterations")
        {
            const char *s = val();
            char rest = '\0'; // a trailing character means a malformed value ("8,3x")
            if (std::sscanf(s, "%d,%d%c", &c.velocity_iterations, &c.position_iterations, &rest) !=
                2)
            {
                std::fprintf(stderr, "sim_box2d: --iterations V,P\n");
                return 2;
            }
        }
        else if (a == "--contact")
        {
            const std::string v = val();
            if (v != "rigid" && v != "penalty")
            {
                std::fprintf(stderr, "sim_box2d: --contact rigid|penalty\n");
                return 2;
            }
            c.contact = v == "rigid" ? CPG_SIM_CONTACT_RIGID : CPG_SIM_CONTACT_PENALTY;
        }
        else if (a == "--substeps")
        {
            const double v = dval();
            if (!(v >= 0 && v <= 1000 && v == static_cast<double>(static_cast<int>(v))))
            {
                std::fprintf(stderr, "sim_box2d: --substeps needs an integer in 0..1000\n");
                return 2;
            }
            c.substeps = static_cast<int>(v);
        }
        else if (a == "--contact-k")
            c.contact_k = dval();
        else if (a == "--contact-c")
            c.contact_c = dval();
        else if (a == "--contact-ct")
            c.contact_ct = dval();
        else if (a == "--quiet")
            quiet = true;
        else if (a == "--paper")
            continue;
        else
        {
            std::fprintf(stderr, "sim_box2d: unknown option '%s' (see --help)\n", a.c_str());
            return 2;
        }
    }
    // at most 1e6 s, as cpg_sim_run, so the tick count fits a long
    if (!(duration >= 0.0 && duration <= 1e6))
    {
        std::fprintf(stderr, "sim_box2d: --duration must be in [0, 1e6] s\n");
        return 2;
    }
    if (demo_given && !model.empty())
    {
        std::fprintf(stderr, "sim_box2d: give --demo or --model, not both\n");
        return 2;
    }
    if (!model.empty())
        c.model_file = model.c_str();
    else
        c.demo_csv = demo.c_str();
    c.log = log_path.empty() ? 0 : 1;

    cpg_sim *sim = nullptr;
    char err[512];
    const int created = cpg_sim_create(&c, &sim, err, sizeof err);
    if (created != CPG_SIM_OK)
    {
        std::fprintf(stderr, "sim_box2d: %s\n", err);
        return created == CPG_SIM_ERR_ARG ? 2 : 1; // a value out of range is a bad option
    }
    // run in 1 s chunks so long runs show progress
    int rc = CPG_SIM_OK;
    const long total = static_cast<long>(duration / c.dt + 0.5);
    const long chunk = static_cast<long>(1.0 / c.dt + 0.5);
    const bool progress = !quiet && duration > 10.0;
    for (long done = 0; done < total && rc == CPG_SIM_OK; done += chunk)
    {
        rc = cpg_sim_step(sim, std::min(chunk, total - done));
        if (progress)
        {
            cpg_sim_state s;
            cpg_sim_get_state(sim, &s);
            std::fprintf(stderr,
                         "\rsim_box2d: t = %6.1f / %.1f s, steps %4d, omega %.3f rad/s, x %.2f m",
                         s.t, duration, s.steps, s.omega_hat, s.hip_x);
        }
    }
    if (progress)
        std::fprintf(stderr, "\n");
    // a fall is a result (exit 0, "fell" in the summary); a controller error is a failure
    int status = 0;
    if (rc == CPG_SIM_ERR_CPG)
    {
        std::fprintf(stderr, "sim_box2d: controller error (see cpg_error in the summary)\n");
        status = 1;
    }
    const size_t n = cpg_sim_summary_json(sim, nullptr, 0);
    std::vector<char> buf(n + 1);
    cpg_sim_summary_json(sim, buf.data(), buf.size());
    std::fputs(buf.data(), stdout);
    if (!summary_path.empty())
    {
        FILE *f = std::fopen(summary_path.c_str(), "w");
        if (f == nullptr || std::fputs(buf.data(), f) < 0 || std::fclose(f) != 0)
        {
            std::fprintf(stderr, "sim_box2d: cannot write '%s'\n", summary_path.c_str());
            status = 1;
        }
    }
    if (!log_path.empty() && cpg_sim_write_log(sim, log_path.c_str()) != CPG_SIM_OK)
    {
        std::fprintf(stderr, "sim_box2d: cannot write '%s'\n", log_path.c_str());
        status = 1;
    }
    cpg_sim_destroy(sim);
    return status;
}
