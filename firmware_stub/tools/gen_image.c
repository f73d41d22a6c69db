// SPDX-License-Identifier: Apache-2.0
/* Prints a controller image: cpg_controller_init of the firmware's def
 * (fw_def.h, compiled with the same FW_N_BASIS and FW_PAPER, FW_LEARN 0) run
 * on the host, written as a const initializer that cpg_controller_restore
 * copies on the MCU (firmware_stub/main.c). The values are exact (float: 9
 * significant digits; Q16.16: the raw integers), so the MCU starts from the
 * bits the host's init made. One build prints its own section (float, or with
 * -DCPG_FIXED_POINT the Q16.16 one); tools/gen_data.sh puts both in
 * data/fw_image*.h. Every field of cpg_controller is named, so a renamed or
 * removed field breaks the image's compile; an added one needs a line here
 * (scripts/test_firmware.sh checks that the images restore what init makes
 * and that the committed ones are those this prints).
 * Usage: gen_image <name>   (the C identifier of the image) */
#include "fw_def.h"

#include <stdio.h>

#define FW_STR(x) #x
#define FW_XSTR(x) FW_STR(x)

static const char *g_name;
static const cpg_controller *g_ctl;

static const char *format(char *buf, size_t len, cpg_scalar v)
{
#if defined(CPG_FIXED_POINT)
    if (v == INT32_MIN)
        snprintf(buf, len, "(-2147483647 - 1)");
    else
        snprintf(buf, len, "%ld", (long)v);
#else
    snprintf(buf, len, "%#.9gf", (double)v);
#endif
    return buf;
}

static const char *lit(cpg_scalar v)
{
    static char buf[40];
    return format(buf, sizeof buf, v);
}

static void scalar(const char *field, cpg_scalar v)
{
    printf(".%s = %s, ", field, lit(v));
}

static void uint(const char *field, unsigned long v)
{
    printf(".%s = %luu, ", field, v);
}

static void sint(const char *field, long v)
{
    printf(".%s = %ld, ", field, v);
}

static void flag(const char *field, bool v)
{
    printf(".%s = %s, ", field, v ? "true" : "false");
}

static void scalars(const char *field, const cpg_scalar *v, int n)
{
    printf(".%s = {", field);
    for (int i = 0; i < n; ++i)
        printf("%s, ", lit(v[i]));
    printf("}, ");
}

/* a pointer of the image as an expression: the model's weights or the
 * image's centre tables (NULL: none of these) */
static const char *where(const void *p)
{
    static char buf[128];
    if (p == NULL)
        return "NULL";
    if (p == fw_model_w_hip)
        return "(cpg_scalar *)" FW_XSTR(fw_model_w_hip);
    if (p == fw_model_w_knee)
        return "(cpg_scalar *)" FW_XSTR(fw_model_w_knee);
    const cpg_scalar *tables = g_ctl->lwr[CPG_TYPE_HIP].cos_c;
    if (p == tables)
        snprintf(buf, sizeof buf, "(cpg_scalar *)%s_centres", g_name);
    else if (p == tables + g_ctl->lwr[CPG_TYPE_HIP].n_basis)
        snprintf(buf, sizeof buf, "(cpg_scalar *)%s_centres + %d", g_name,
                 g_ctl->lwr[CPG_TYPE_HIP].n_basis);
    else
    {
        fprintf(stderr, "gen_image: a pointer of the controller is none of the image's\n");
        return NULL;
    }
    return buf;
}

static int pointer(const char *field, const void *p)
{
    const char *e = where(p);
    if (e == NULL)
        return 1;
    printf(".%s = %s, ", field, e);
    return 0;
}

static void cycle_pair(const cpg_scalar v[2])
{
    printf("{%s, ", lit(v[0]));
    printf("%s}, ", lit(v[1]));
}

static void osc(const cpg_osc *o)
{
    printf("{");
    scalar("phi", o->phi);
    scalar("r", o->r);
    scalar("omega", o->omega);
    scalar("r0", o->r0);
    scalar("mu", o->mu);
#if defined(CPG_FIXED_POINT)
    uint("phi_sub", o->phi_sub);
#endif
    printf(".def = {");
    scalar("omega", o->def.omega);
    scalar("r0", o->def.r0);
    scalar("mu", o->def.mu);
    scalar("phi0", o->def.phi0);
    scalar("r_init", o->def.r_init);
    printf("}},\n");
}

static void gait(const cpg_gait *g)
{
    printf("    .gait = {\n    .osc = {\n");
    for (int j = 0; j < CPG_JOINT_COUNT; ++j)
    {
        printf("        ");
        osc(&g->osc[j]);
    }
    printf("    },\n    ");
    scalar("omega_hat", g->omega_hat);
    scalar("t_since_strike", g->t_since_strike);
    scalar("time", g->time);
    sint("stance_leg", g->stance_leg);
    uint("steps", g->steps);
    printf(".contact_prev = {%s, %s}, ", g->contact_prev[0] ? "true" : "false",
           g->contact_prev[1] ? "true" : "false");
    scalars("air_time", g->air_time, CPG_LEG_COUNT);
#if defined(CPG_FIXED_POINT)
    uint("strike_sub", g->strike_sub);
    uint("time_sub", g->time_sub);
    scalar("w_dt", g->w_dt);
#endif
    printf("\n    .def = {");
    scalar("omega0", g->def.omega0);
    scalar("K", g->def.K);
    scalar("r0", g->def.r0);
    scalar("mu", g->def.mu);
    scalar("refractory_s", g->def.refractory_s);
    scalar("min_swing_s", g->def.min_swing_s);
    scalar("meas_ratio_max", g->def.meas_ratio_max);
    scalar("omega_min", g->def.omega_min);
    scalar("omega_max", g->def.omega_max);
    flag("adapt", g->def.adapt);
    flag("alternate", g->def.alternate);
    printf("}},\n");
}

static int print_image(const cpg_controller *c)
{
    const int n = c->lwr[CPG_TYPE_HIP].n_basis;
    printf("/// Centre tables of the image: cos c_k, then sin c_k (%d) [-].\n", 2 * n);
    printf("static const cpg_scalar %s_centres[%d] = {\n    ", g_name, 2 * n);
    for (int i = 0; i < 2 * n; ++i)
    {
        const cpg_scalar v = i < n ? c->lwr[0].cos_c[i] : c->lwr[0].sin_c[i - n];
        printf("%s,%s", lit(v), i % 6 == 5 ? "\n    " : " ");
    }
    printf("\n};\n\n");
    printf("/// The controller cpg_controller_init makes of the def (fw_def.h).\n");
    printf("static const cpg_controller %s = {\n    .lwr = {\n", g_name);
    int bad = 0;
    for (int t = 0; t < CPG_TYPE_COUNT; ++t)
    {
        const cpg_lwr *l = &c->lwr[t];
        printf("        {");
        sint("n_basis", l->n_basis);
        sint("n_half", l->n_half);
        scalar("dc", l->dc);
        bad |= pointer("w", l->w);
        bad |= pointer("cos_c", l->cos_c);
        bad |= pointer("sin_c", l->sin_c);
        bad |= pointer("P", l->P);
        uint("n_updates", l->n_updates);
        uint("n_skipped", l->n_skipped);
        uint("n_saturated", l->n_saturated);
        printf("\n         .def = {");
        scalar("h", l->def.h);
        scalar("psi_min", l->def.psi_min);
        scalar("lambda", l->def.lambda);
        scalar("p0", l->def.p0);
        uint("kernel", l->def.kernel);
        flag("learn", l->def.learn);
        printf("}},\n");
    }
    printf("    },\n    .dmp = {\n");
    for (int j = 0; j < CPG_JOINT_COUNT; ++j)
    {
        const cpg_dmp *d = &c->dmp[j];
        printf("        {");
        scalar("y", d->y);
        scalar("z", d->z);
        scalar("ydot", d->ydot);
        scalar("f", d->f);
        scalar("y_m", d->y_m);
        printf(".lwr = NULL, "); /* restore points it at the copy's regressor */
        printf("\n         .def = {");
        scalar("alpha_z", d->def.alpha_z);
        scalar("beta_z", d->def.beta_z);
        scalar("y_m", d->def.y_m);
        scalar("y0", d->def.y0);
        scalar("z0", d->def.z0);
        uint("target", d->def.target);
        printf("}},\n");
    }
    printf("    },\n    ");
    scalars("teach_z", c->teach_z, CPG_JOINT_COUNT);
    printf("\n");
    gait(&c->gait);
    printf("    .pd = {\n");
    for (int j = 0; j < CPG_JOINT_COUNT; ++j)
    {
        const cpg_pd *p = &c->pd[j];
        printf("        {");
        scalar("tau", p->tau);
        scalar("tau_peak", p->tau_peak);
        uint("n_saturated", p->n_saturated);
        printf(".def = {");
        scalar("kp", p->def.kp);
        scalar("kd", p->def.kd);
        scalar("tau_max", p->def.tau_max);
        printf("}},\n");
    }
    printf("    },\n    .cycle_y = {");
    for (int t = 0; t < CPG_TYPE_COUNT; ++t)
        cycle_pair(c->cycle_y[t]);
    printf("},\n    .cycle_z = {");
    for (int t = 0; t < CPG_TYPE_COUNT; ++t)
        cycle_pair(c->cycle_z[t]);
    printf("},\n    ");
    scalars("q_start", c->q_start, CPG_JOINT_COUNT);
    scalar("time", c->time);
    scalar("hip_offset", c->hip_offset);
    scalar("place_v", c->place_v);
    scalar("place_a", c->place_a);
    scalar("place_dt", c->place_dt);
#if defined(CPG_FIXED_POINT)
    uint("time_sub", c->time_sub);
#endif
    printf("\n    ");
    sint("mode", c->mode);
    uint("learn_slot", c->learn_slot);
    flag("started", c->started);
    flag("lead_lifted", c->lead_lifted);
    const cpg_controller_kept *k = &c->def;
    printf("\n    .def = {");
    scalars("z0", k->z0, CPG_TYPE_COUNT);
    scalar("startup_duration", k->startup_duration);
    scalar("startup_knee_lift", k->startup_knee_lift);
    scalar("startup_timeout", k->startup_timeout);
    scalar("phase_coupling", k->phase_coupling);
    printf("\n            ");
    scalar("phase_error_max", k->phase_error_max);
    scalar("level_gain", k->level_gain);
    scalar("level_shank_ratio", k->level_shank_ratio);
    scalar("level_offset_max", k->level_offset_max);
    printf("\n            ");
    scalar("retract_q", k->retract_q);
    scalar("retract_phase", k->retract_phase);
    printf("\n            ");
    scalar("place_hip", k->place_hip);
    scalar("place_knee", k->place_knee);
    scalar("place_v0", k->place_v0);
    scalar("place_rate", k->place_rate);
    scalar("q_limit", k->q_limit);
    scalar("dt_max", k->dt_max);
    printf(".neg = {%s, %s}, ", k->neg[0] ? "true" : "false", k->neg[1] ? "true" : "false");
    uint("startup_leg", k->startup_leg);
    flag("learn", k->learn);
    uint("learn_every", k->learn_every);
    flag("weights_in_place", k->weights_in_place);
    printf("},\n};\n");
    return bad;
}

int main(int argc, char **argv)
{
    if (argc != 2)
    {
        fprintf(stderr, "usage: gen_image <name>\n");
        return 1;
    }
    g_name = argv[1];
    const cpg_controller_def def = fw_def();
    static cpg_scalar storage[CPG_CONTROLLER_STORAGE_LEN_IN_PLACE(FW_N_BASIS)];
    static cpg_controller ctl;
    const cpg_status s =
        cpg_controller_init(&ctl, &def, storage, sizeof storage / sizeof storage[0]);
    if (s != CPG_OK)
    {
        fprintf(stderr, "gen_image: cpg_controller_init refused the firmware's def (%d)\n", (int)s);
        return 2;
    }
    g_ctl = &ctl;
    return print_image(&ctl) ? 2 : 0;
}
