#include "learn.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace cpgsim
{

namespace
{
constexpr double kPi = 3.14159265358979323846;

std::vector<std::string> split(const std::string &s, char sep)
{
    std::vector<std::string> out;
    std::string cur;
    std::istringstream is(s);
    while (std::getline(is, cur, sep))
        out.push_back(cur);
    return out;
}

double to_num(const std::string &s, const std::string &what)
{
    size_t used = 0;
    double v = 0.0;
    try
    {
        v = std::stod(s, &used);
    }
    catch (const std::exception &)
    {
        throw std::runtime_error("not a number for " + what + ": '" + s + "'");
    }
    if (used == 0 || !std::isfinite(v))
        throw std::runtime_error("bad number for " + what + ": '" + s + "'");
    return v;
}

// A joint angle cell [deg] -> [rad]; beyond a full turn it is not a joint angle in degrees
// (and it would overflow the float DMP).
double to_angle(const std::string &s, const std::string &what)
{
    const double deg = to_num(s, what);
    if (std::fabs(deg) > 360.0)
        throw std::runtime_error(what + " = " + s + " is beyond +-360 deg");
    return deg * kPi / 180.0;
}

// Least squares of a Fourier series of n_harm harmonics of base frequency w0,
// by the normal equations (double precision, Gauss-Jordan with pivoting).
std::vector<double> fourier_fit(const std::vector<double> &t, const std::vector<double> &y,
                                double w0, int n_harm)
{
    const int p = 2 * n_harm + 1;
    if (static_cast<int>(t.size()) < p)
        throw std::runtime_error("demo: too few samples for the Fourier fit");
    std::vector<double> A(static_cast<size_t>(p * (p + 1)), 0.0);
    std::vector<double> row(static_cast<size_t>(p));
    for (size_t i = 0; i < t.size(); ++i)
    {
        row[0] = 1.0;
        for (int k = 1; k <= n_harm; ++k)
        {
            row[static_cast<size_t>(2 * k - 1)] = std::cos(k * w0 * t[i]);
            row[static_cast<size_t>(2 * k)] = std::sin(k * w0 * t[i]);
        }
        for (int a = 0; a < p; ++a)
        {
            for (int b = 0; b < p; ++b)
                A[static_cast<size_t>(a * (p + 1) + b)] +=
                    row[static_cast<size_t>(a)] * row[static_cast<size_t>(b)];
            A[static_cast<size_t>(a * (p + 1) + p)] += row[static_cast<size_t>(a)] * y[i];
        }
    }
    for (int c = 0; c < p; ++c)
    {
        int piv = c;
        for (int r = c + 1; r < p; ++r)
            if (std::fabs(A[static_cast<size_t>(r * (p + 1) + c)]) >
                std::fabs(A[static_cast<size_t>(piv * (p + 1) + c)]))
                piv = r;
        if (std::fabs(A[static_cast<size_t>(piv * (p + 1) + c)]) < 1e-12)
            throw std::runtime_error("demo: singular Fourier fit");
        for (int b = 0; b <= p; ++b)
            std::swap(A[static_cast<size_t>(c * (p + 1) + b)],
                      A[static_cast<size_t>(piv * (p + 1) + b)]);
        const double d = A[static_cast<size_t>(c * (p + 1) + c)];
        for (int b = 0; b <= p; ++b)
            A[static_cast<size_t>(c * (p + 1) + b)] /= d;
        for (int r = 0; r < p; ++r)
            if (r != c)
            {
                const double f = A[static_cast<size_t>(r * (p + 1) + c)];
                for (int b = 0; b <= p; ++b)
                    A[static_cast<size_t>(r * (p + 1) + b)] -=
                        f * A[static_cast<size_t>(c * (p + 1) + b)];
            }
    }
    std::vector<double> coef(static_cast<size_t>(p));
    for (int a = 0; a < p; ++a)
        coef[static_cast<size_t>(a)] = A[static_cast<size_t>(a * (p + 1) + p)];
    return coef;
}

double fourier_eval(const std::vector<double> &c, double w0, double t)
{
    double v = c[0];
    const int n_harm = static_cast<int>(c.size() - 1) / 2;
    for (int k = 1; k <= n_harm; ++k)
        v += c[static_cast<size_t>(2 * k - 1)] * std::cos(k * w0 * t) +
             c[static_cast<size_t>(2 * k)] * std::sin(k * w0 * t);
    return v;
}

void check(cpg_status s, const char *what)
{
    if (s != CPG_OK)
        throw std::runtime_error(std::string(what) + ": " + cpg_status_str(s));
}
} // namespace

namespace
{
// The CSV after opening (see load_demo). Throws std::runtime_error.
Demo parse_demo(std::istream &in, int n_harm, double rate_hz)
{
    std::string line;
    int c_t = -1, c_hip = -1, c_knee = -1;
    std::vector<double> t, hip, knee;
    while (std::getline(in, line))
    {
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        if (line.empty() || line[0] == '#')
            continue;
        const auto f = split(line, ',');
        if (c_t < 0)
        {
            for (int i = 0; i < static_cast<int>(f.size()); ++i)
            {
                if (f[static_cast<size_t>(i)] == "time_s")
                    c_t = i;
                else if (f[static_cast<size_t>(i)] == "hip_deg")
                    c_hip = i;
                else if (f[static_cast<size_t>(i)] == "knee_deg")
                    c_knee = i;
            }
            if (c_t < 0 || c_hip < 0 || c_knee < 0)
                throw std::runtime_error("needs columns time_s, hip_deg, knee_deg");
            continue;
        }
        const int need = std::max(c_t, std::max(c_hip, c_knee));
        if (static_cast<int>(f.size()) <= need)
            throw std::runtime_error("short row '" + line + "'");
        t.push_back(to_num(f[static_cast<size_t>(c_t)], "time_s"));
        hip.push_back(to_angle(f[static_cast<size_t>(c_hip)], "hip_deg"));
        knee.push_back(to_angle(f[static_cast<size_t>(c_knee)], "knee_deg"));
    }
    if (t.size() < 8)
        throw std::runtime_error("too few rows");
    for (size_t i = 1; i < t.size(); ++i)
        if (!(t[i] > t[i - 1]))
            throw std::runtime_error("time_s must increase");
    // the last row is the next heel strike (phase 100 % = phase 0): it sets the period, then goes
    const double period = t.back() - t.front();
    const double t0 = t.front();
    t.pop_back();
    hip.pop_back();
    knee.pop_back();
    for (auto &v : t)
        v -= t0;
    const double w0 = 2.0 * kPi / period;
    Demo d;
    d.period_s = period;
    const int n = static_cast<int>(std::lround(period * rate_hz));
    d.dt = period / n;
    const std::vector<double> ch = fourier_fit(t, hip, w0, n_harm);
    const std::vector<double> ck = fourier_fit(t, knee, w0, n_harm);
    for (int i = 0; i < n; ++i)
    {
        d.y[0].push_back(fourier_eval(ch, w0, i * d.dt));
        d.y[1].push_back(fourier_eval(ck, w0, i * d.dt));
    }
    return d;
}
} // namespace

Demo load_demo(const std::string &csv_path, int n_harm, double rate_hz)
{
    std::ifstream in(csv_path);
    if (!in)
        throw std::runtime_error("cannot open demo CSV '" + csv_path + "'");
    try
    {
        return parse_demo(in, n_harm, rate_hz);
    }
    catch (const std::runtime_error &e)
    {
        throw std::runtime_error("demo CSV '" + csv_path + "': " + e.what());
    }
}

namespace
{
constexpr double kKernelWidthPerBasis = 5.6; // h = 5.6 N = 140 at N = 25 [-]
constexpr double kAlphaZ = 20.0;             // beta_z = alpha_z / 4: critically damped [-]
} // namespace

Model learn_model(const Demo &demo, const std::string &source, int n_basis)
{
    Model m;
    m.source = source;
    m.learner = "batch";
    m.period_s = demo.period_s;
    m.omega_demo = 2.0 * kPi / demo.period_s;
    m.n_basis = n_basis;
    const size_t n = demo.y[0].size();
    const int periods = 3;
    // The same kernel width and DMP gains as `python -m cpg fit` (python/cpg/learn.py,
    // tuned on the bundled cycle), so both learners build the same kind of model.
    cpg_lwr_def ld = cpg_lwr_default_def();
    ld.n_basis = n_basis;
    ld.h = cpg_from_float(static_cast<float>(kKernelWidthPerBasis * n_basis));
    ld.learn = true;
    m.kernel = ld.kernel;
    m.h = kKernelWidthPerBasis * n_basis;
    std::vector<cpg_scalar> storage(cpg_lwr_storage_len(n_basis, true));
    const cpg_scalar omega = cpg_from_float(static_cast<float>(m.omega_demo));
    const cpg_scalar dt = cpg_from_float(static_cast<float>(demo.dt));
    for (int type = 0; type < 2; ++type)
    {
        const std::vector<double> &y = demo.y[static_cast<size_t>(type)];
        double mean = 0.0;
        for (double v : y)
            mean += v;
        mean /= static_cast<double>(n);
        m.y_m[static_cast<size_t>(type)] = mean;
        cpg_lwr lwr;
        check(cpg_lwr_init(&lwr, &ld, storage.data(), storage.size()), "lwr init");
        cpg_dmp_def dd = cpg_dmp_default_def();
        dd.alpha_z = cpg_from_float(static_cast<float>(kAlphaZ));
        dd.beta_z = cpg_from_float(static_cast<float>(kAlphaZ / 4.0));
        dd.y_m = cpg_from_float(static_cast<float>(mean));
        dd.y0 = cpg_from_float(static_cast<float>(y[0]));
        m.alpha_z = cpg_to_float(dd.alpha_z);
        m.beta_z = cpg_to_float(dd.beta_z);
        cpg_dmp dmp;
        check(cpg_dmp_init(&dmp, &dd, &lwr), "dmp init");
        std::vector<cpg_scalar> phi(n), r(n), target(n);
        for (int p = 0; p < periods; ++p)
            for (size_t i = 0; i < n; ++i)
            {
                const double y0 = y[i];
                const double y1 = y[(i + 1) % n]; // periodic forward difference
                cpg_scalar f;
                check(cpg_dmp_teach(&dmp, cpg_from_float(static_cast<float>(y0)),
                                    cpg_from_float(static_cast<float>((y1 - y0) / demo.dt)), omega,
                                    dt, &f),
                      "dmp teach");
                if (p == periods - 1)
                {
                    phi[i] = cpg_from_float(static_cast<float>(2.0 * kPi * static_cast<double>(i) /
                                                               static_cast<double>(n)));
                    r[i] = cpg_from_float(1.0f);
                    target[i] = f;
                }
            }
        check(cpg_lwr_fit_batch(&lwr, phi.data(), r.data(), target.data(), n), "lwr fit");
        std::vector<cpg_scalar> w(static_cast<size_t>(2 * n_basis));
        check(cpg_lwr_get_weights(&lwr, w.data(), w.size()), "lwr weights");
        for (cpg_scalar v : w)
            m.w[static_cast<size_t>(type)].push_back(cpg_to_float(v));

        // Reproduction check: run the learned DMP on the demo's phase grid for
        // 3 periods and compare the last one with the demo.
        cpg_osc_def od = cpg_osc_default_def();
        od.omega = omega;
        cpg_osc osc;
        check(cpg_osc_init(&osc, &od), "osc init");
        cpg_dmp run;
        check(cpg_dmp_init(&run, &dd, &lwr), "dmp init");
        double se = 0.0;
        for (int p = 0; p < periods; ++p)
            for (size_t i = 0; i < n; ++i)
            {
                osc.phi = cpg_from_float(static_cast<float>(2.0 * kPi * static_cast<double>(i) /
                                                            static_cast<double>(n)));
                check(cpg_dmp_step(&run, &osc, dt), "dmp step");
                if (p == periods - 1)
                {
                    const double e = cpg_to_float(run.y) - y[(i + 1) % n];
                    se += e * e;
                }
            }
        m.fit_rms[type] = std::sqrt(se / static_cast<double>(n));
    }
    return m;
}

namespace
{
// The lines after the version line, up to 'end'. Throws std::runtime_error.
Model parse_model_body(std::istream &in)
{
    std::string line;
    Model m;
    bool seen_end = false, has_basis = false, has_h = false, has_period = false;
    bool has_joint[2] = {false, false};
    bool has_alpha = false, has_beta = false, has_kernel = false;
    while (std::getline(in, line))
    {
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        if (line.empty() || line[0] == '#')
            continue;
        std::istringstream is(line);
        std::string key;
        is >> key;
        auto rest = [&]()
        {
            std::string r;
            std::getline(is, r);
            const size_t b = r.find_first_not_of(" \t");
            return b == std::string::npos ? std::string() : r.substr(b);
        };
        auto num = [&](const char *what)
        {
            std::string tok;
            if (!(is >> tok))
                throw std::runtime_error("missing value for " + std::string(what));
            return to_num(tok, what);
        };
        if (key == "end")
        {
            seen_end = true;
            break;
        }
        else if (key == "source")
            m.source = rest();
        else if (key == "learner")
            m.learner = rest();
        else if (key == "period_s")
        {
            m.period_s = num("period_s");
            has_period = true;
        }
        else if (key == "omega_demo")
            m.omega_demo = num("omega_demo");
        else if (key == "alpha_z")
        {
            m.alpha_z = num("alpha_z");
            has_alpha = true;
        }
        else if (key == "beta_z")
        {
            m.beta_z = num("beta_z");
            has_beta = true;
        }
        else if (key == "kernel")
        {
            const std::string k = rest();
            if (k == "von_mises")
                m.kernel = CPG_KERNEL_VON_MISES;
            else if (k == "gaussian")
                m.kernel = CPG_KERNEL_GAUSSIAN;
            else
                throw std::runtime_error("unknown kernel '" + k + "'");
            has_kernel = true;
        }
        else if (key == "n_basis")
        {
            const double v = num("n_basis");
            if (v != std::floor(v) || v < 2 || v > CPG_LWR_MAX_BASIS)
                throw std::runtime_error("bad n_basis");
            m.n_basis = static_cast<int>(v);
            has_basis = true;
        }
        else if (key == "h")
        {
            m.h = num("h");
            has_h = true;
        }
        else if (key == "joint")
        {
            if (!has_basis)
                throw std::runtime_error("n_basis must come before the joints");
            std::string name, tag;
            is >> name;
            const int type = name == "hip" ? 0 : (name == "knee" ? 1 : -1);
            if (type < 0)
                throw std::runtime_error("unknown joint '" + name + "'");
            if (!(is >> tag) || tag != "y_m")
                throw std::runtime_error("joint line needs y_m");
            m.y_m[static_cast<size_t>(type)] = num("y_m");
            if (!(is >> tag) || tag != "w")
                throw std::runtime_error("joint line needs w");
            std::vector<double> w;
            std::string tok;
            while (is >> tok)
                w.push_back(to_num(tok, "w"));
            if (static_cast<int>(w.size()) != 2 * m.n_basis)
                throw std::runtime_error("joint " + name + " has " + std::to_string(w.size()) +
                                         " weights, expected " + std::to_string(2 * m.n_basis));
            m.w[static_cast<size_t>(type)] = w;
            has_joint[type] = true;
        }
        else
            throw std::runtime_error("unknown key '" + key + "'");
    }
    if (!seen_end)
        throw std::runtime_error("missing 'end'");
    if (!has_basis || !has_h || !has_period || !has_joint[0] || !has_joint[1] || !has_alpha ||
        !has_beta || !has_kernel)
        throw std::runtime_error("missing key (need period_s, alpha_z, beta_z, kernel, "
                                 "n_basis, h, joint hip, joint knee)");
    if (!(m.period_s > 0.0) || !(m.h > 0.0) || !(m.alpha_z > 0.0) || !(m.beta_z > 0.0))
        throw std::runtime_error("period_s, h, alpha_z, beta_z must be > 0");
    if (m.omega_demo <= 0.0)
        m.omega_demo = 2.0 * kPi / m.period_s;
    return m;
}
} // namespace

Model read_model(const std::string &path)
{
    std::ifstream in(path);
    if (!in)
        throw std::runtime_error("cannot open model '" + path + "'");
    std::string line;
    if (!std::getline(in, line) || (line != "libcpg-model 1" && line != "libcpg-model 1\r"))
        throw std::runtime_error("model '" + path + "': first line must be 'libcpg-model 1'");
    try
    {
        return parse_model_body(in);
    }
    catch (const std::runtime_error &e)
    {
        // name the file: the parser's messages (and to_num's) only name the key
        throw std::runtime_error("model '" + path + "': " + e.what());
    }
}

} // namespace cpgsim
