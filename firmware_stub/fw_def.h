// SPDX-License-Identifier: Apache-2.0
/* The firmware's controller def, in one place: main.c initialises with it
 * (the learning images) and tools/gen_image.c runs init on it on the host to
 * make the controller images the runtime images restore (data/fw_image*.h).
 *
 * Build options: FW_N_BASIS (25 or 50), FW_LEARN (0: runtime, weights read in
 * place from flash; 1: on-line RLS, the controller default learn_every 4),
 * FW_PAPER (0: the walking defaults, phase coupling k_c = 8 /s as the sim's
 * cpg_sim_default_config; 1: the paper's reset-only network, k_c = 0), FW_SIM (1: the
 * walking defaults plus the tick's optional terms the sim's defaults turn on: hip level
 * calibration 0.3, swing-leg retraction 0.05 rad from phase 5.4, foot placement 0.4 rad s/m
 * above 0.8 m/s; bench_firmware.sh measures what they cost). */
#ifndef FW_DEF_H
#define FW_DEF_H

#include "cpg/cpg.h"

#ifndef FW_N_BASIS
#define FW_N_BASIS 25
#endif
#ifndef FW_LEARN
#define FW_LEARN 0
#endif
#ifndef FW_PAPER
#define FW_PAPER 0
#endif
#ifndef FW_SIM
#define FW_SIM 0
#endif
#if FW_PAPER
#define FW_PHASE_COUPLING 0.0
#else
#define FW_PHASE_COUPLING 8.0
#endif

/* the learned model (python -m cpg export-header), one header per kernel count */
#if FW_N_BASIS == 25
#include "fw_model25.h"
#define fw_model_apply fw_model25_apply
#define fw_model_w_hip fw_model25_w_hip
#define fw_model_w_knee fw_model25_w_knee
#elif FW_N_BASIS == 50
#include "fw_model50.h"
#define fw_model_apply fw_model50_apply
#define fw_model_w_hip fw_model50_w_hip
#define fw_model_w_knee fw_model50_w_knee
#else
#error "FW_N_BASIS must be 25 or 50 (data/fw_model25.h, data/fw_model50.h)"
#endif

/* Kernels, DMP gains and weights as learned (copied by init, or read in place
 * by a runtime image), learning and the network as the build options say. */
static inline cpg_controller_def fw_def(void)
{
    cpg_controller_def def = cpg_controller_default_def();
    (void)fw_model_apply(&def); /* CPG_OK: the generated values are valid */
    def.lwr.learn = FW_LEARN != 0;
    def.weights_in_place = FW_LEARN == 0;
    def.phase_coupling = CPG_S(FW_PHASE_COUPLING);
#if FW_SIM /* the values of sim_box2d's cpg_sim_default_config */
    def.level_gain = CPG_S(0.3);
    def.retract_angle = CPG_S(0.05);
    def.place_gain = CPG_S(0.4);
#endif
    return def;
}

#endif /* FW_DEF_H */
