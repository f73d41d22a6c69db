#include "cpg/cpg.h"
#include <stdio.h>
#include <math.h>
int main(void)
{
    cpg_controller_def d = cpg_controller_default_def();
    static cpg_scalar st[CPG_CONTROLLER_STORAGE_LEN(25, 0)];
    static float w[50];
    for (int k = 0; k < 25; ++k) { w[2*k] = 0.3f; w[2*k+1] = 0.1f; }
    d.weights[0] = w; d.weights[1] = w;
    cpg_controller c;
    cpg_status s = cpg_controller_init(&c, &d, st, sizeof st / sizeof st[0]);
    printf("init %s\n", cpg_status_str(s));
    cpg_sensors in = {{0}};
    cpg_output out;
    for (int i = 0; i < 3000; ++i) {
        in.contact[0] = (i % 400) < 200; in.contact[1] = !in.contact[0];
        s = cpg_controller_tick(&c, &in, 0.001f, &out);
        if (s) { printf("tick %d %s\n", i, cpg_status_str(s)); return 1; }
        if (out.heel_strike >= 0) printf("t=%.3f hs=%d T=%.3f w=%.3f mode=%d\n", i*0.001, out.heel_strike, (double)out.t_step, (double)out.omega_hat, out.mode);
    }
    printf("tau %f %f %f %f\n", (double)out.torque[0], (double)out.torque[1], (double)out.torque[2], (double)out.torque[3]);
    return s != CPG_OK;
}
