// SPDX-License-Identifier: Apache-2.0
/* What the forcing-term shortcuts cost in accuracy, measured (host; built
 * against the float and the Q16.16 library). For the bundled model (N = 25 and
 * 50, r = 0.7) on 20000 phases in [0, 2pi):
 *   window   |f over the 2 n_half + 1 kernels around phi - f over all N| in
 *            float64: the truncation of the kernel window;
 *   library  |cpg_lwr_predict - windowed float64 reference|: everything else
 *            (cos(phi - c) from precomputed centre cos/sin, float or Q16.16
 *            arithmetic, libm or table exp/sin/cos);
 * both in rad and relative to max |f|. Prints "SHORTCUT ..." lines; exits 1
 * when the library's error exceeds LIBRARY_MAX (Q16.16 arithmetic over the
 * window measures below 3e-4 rad; a wrapped product once gave 0.6). */
#include "cpg/cpg.h"

#include "fw_model25.h"
#include "fw_model50.h"

#include <math.h>
#include <stdio.h>

#define LIBRARY_MAX 1e-3 /* rad */

static int run(const char *name, const cpg_scalar *w, int n, cpg_scalar h_s)
{
    cpg_lwr_def d = cpg_lwr_default_def();
    d.n_basis = n;
    d.h = h_s;
    d.learn = false;
    static cpg_scalar st[CPG_LWR_STORAGE_LEN(64, 0)];
    cpg_lwr lwr;
    if (cpg_lwr_init(&lwr, &d, st, sizeof st / sizeof st[0]) != CPG_OK ||
        cpg_lwr_set_weights(&lwr, w, 2u * (size_t)n) != CPG_OK)
    {
        printf("SHORTCUT %s N=%d: FAIL, the model is refused\n", name, n);
        return 1;
    }
    const double h = (double)cpg_to_float(h_s), r = (double)cpg_to_float(cpg_from_float(0.7f)),
                 dc = 2.0 * M_PI / n;
    double e_win = 0.0, e_lib = 0.0, f_max = 0.0;
    for (int i = 0; i < 20000; ++i)
    {
        const cpg_scalar phi_s = cpg_from_float((float)(2.0 * M_PI * i / 20000.0));
        const double phi = (double)cpg_to_float(phi_s);
        double num = 0.0, den = 0.0, wnum = 0.0, wden = 0.0;
        const int k_near = (int)floor(phi / dc + 0.5);
        for (int k = 0; k < n; ++k)
        {
            const double psi = exp(h * (cos(phi - k * dc) - 1.0));
            const double loc = (double)cpg_to_float(w[2 * k]) * r * cos(phi) +
                               (double)cpg_to_float(w[2 * k + 1]) * r * sin(phi);
            num += psi * loc;
            den += psi;
            int dk = ((k - k_near) % n + n) % n;
            if (dk > n / 2)
                dk -= n;
            if (dk >= -lwr.n_half && dk <= lwr.n_half)
            {
                wnum += psi * loc;
                wden += psi;
            }
        }
        cpg_scalar f;
        (void)cpg_lwr_predict(&lwr, phi_s, cpg_from_float(0.7f), &f);
        const double full = num / den, win = wnum / wden;
        e_win = fmax(e_win, fabs(win - full));
        e_lib = fmax(e_lib, fabs((double)cpg_to_float(f) - win));
        f_max = fmax(f_max, fabs(full));
    }
    printf("SHORTCUT %s %s N=%d window=%d kernels: window %.2e rad (%.1e rel), library %.2e rad "
           "(%.1e rel), max|f| %.3f rad%s\n",
           cpg_is_fixed_point() ? "Q16.16" : "float", name, n, 2 * lwr.n_half + 1, e_win,
           e_win / f_max, e_lib, e_lib / f_max, f_max,
           e_lib <= LIBRARY_MAX ? "" : " FAIL (library above 1e-3 rad)");
    return e_lib <= LIBRARY_MAX ? 0 : 1;
}

int main(void)
{
    int bad = run("hip", fw_model25_w_hip, 25, FW_MODEL25_H);
    bad |= run("knee", fw_model25_w_knee, 25, FW_MODEL25_H);
    bad |= run("hip", fw_model50_w_hip, 50, FW_MODEL50_H);
    bad |= run("knee", fw_model50_w_knee, 50, FW_MODEL50_H);
    return bad;
}
