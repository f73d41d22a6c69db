// SPDX-License-Identifier: Apache-2.0
/* Firmware stub: libcpg's controller at 1 kHz on a Cortex-M.
 *
 * SysTick interrupts every 1 ms; the handler reads the encoders and foot
 * switches through the HAL, runs cpg_controller_tick, and writes the torques.
 * Any sensor out of range or controller error takes the safe-stop path
 * (torques zero, drivers off, latched). The learned model is compiled in
 * (data/fw_model25.h or fw_model50.h, `python -m cpg export-header` of a batch
 * fit of the bundled human gait cycle; tools/gen_data.sh regenerates them).
 *
 * Measurement (QEMU, run with -icount shift=0: one instruction per ns): the
 * SysTick down-counter is read around cpg_controller_tick; a calibration loop
 * of known length converts counts to instructions. The figures are
 * instructions, not cycles (QEMU does not model pipeline timing or wait states).
 *
 * Start-up: the learning images run cpg_controller_init on the def of
 * fw_def.h; the runtime images restore the controller that init makes on the
 * host (cpg_controller_restore of a const image in flash, data/fw_image*.h,
 * tools/gen_image.c), so that neither init nor its validation is linked.
 *
 * Build options (CMake sets them): FW_N_BASIS, FW_LEARN, FW_PAPER and FW_SIM (fw_def.h),
 * FW_INIT (1: a runtime image initialises as the learning images do, the host
 * check that an image restores what init makes), FW_SYSCLK_HZ (SysTick clock
 * of the board). With FW_HOST the same loop runs on the host without SysTick,
 * for comparisons. */
#include "hal.h"

#include "cpg/cpg.h"

#include <stdint.h>

/* 2 instructions per iteration; ARMv6-M gcc emits divided syntax (sub sets flags) */
#if defined(__ARM_ARCH_6M__)
#define FW_LOOP_ASM "1: sub %0, #1\n\tbne 1b"
#else
#define FW_LOOP_ASM "1: subs %0, %0, #1\n\tbne 1b"
#endif

#include "fw_def.h"

#ifndef FW_INIT
#define FW_INIT FW_LEARN
#endif
#ifndef FW_SYSCLK_HZ
#define FW_SYSCLK_HZ 25000000u
#endif
#define FW_TICK_HZ 1000u

/* the controller images (tools/gen_image.c), one per runtime configuration */
#if !FW_INIT
#if FW_LEARN
#error "an image reads its weights in place: the learning images initialise (FW_INIT 1)"
#elif FW_N_BASIS == 25 && FW_PAPER
#include "fw_image25_paper.h"
#define fw_image fw_image25_paper
#elif FW_N_BASIS == 25 && FW_SIM
#include "fw_image25_sim.h"
#define fw_image fw_image25_sim
#elif FW_N_BASIS == 25
#include "fw_image25.h"
#define fw_image fw_image25
#elif FW_N_BASIS == 50 && !FW_PAPER && !FW_SIM
#include "fw_image50.h"
#define fw_image fw_image50
#else
#error "no controller image for this configuration (tools/gen_data.sh)"
#endif
#endif

static cpg_controller fw_ctl;
/* learning needs the weights in RAM; a runtime image initialised here reads
 * them in place (const, in flash) and keeps only the centre tables in
 * storage; a restored image has its tables in flash too */
#if FW_LEARN
static cpg_scalar fw_storage[CPG_CONTROLLER_STORAGE_LEN(FW_N_BASIS, 1)];
#elif FW_INIT
static cpg_scalar fw_storage[CPG_CONTROLLER_STORAGE_LEN_IN_PLACE(FW_N_BASIS)];
#endif
#if FW_INIT
#define FW_STORAGE_BYTES ((uint32_t)sizeof fw_storage)
#else
#define FW_STORAGE_BYTES 0u
#endif
static volatile bool fw_done;
/* the 1 kHz tick's period, converted once: exact in both builds (a Q16.16
 * CPG_S(0.001) is 1.0071 ms) at no cost per tick (cpg_controller_tick_ts) */
#define FW_TICK_US 1000u
static cpg_tstep fw_tick_period;

/* per-tick measurement, SysTick counts */
static uint32_t fw_ticks, fw_count_max;
static uint64_t fw_count_sum;
/* painted stack [bytes]: cpg_controller_init, and the most any cpg_controller_tick used */
static uint32_t fw_stack_init, fw_stack_tick;

#if !defined(FW_HOST)
/* Stack painting: the window below the caller's stack pointer is filled with a
 * pattern before the call and scanned from the bottom after it; the depth of
 * the deepest overwritten word is the call's stack use, every callee (libm,
 * libgcc) included. Inline with register-only loops, so that the caller's own
 * frame is not moved by the measurement. */
#define FW_PAINT 0xC5ACCE55u
#define FW_STACK_WINDOW 8192u
static inline __attribute__((always_inline)) uint32_t fw_sp(void)
{
    uint32_t sp;
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    return sp;
}
static inline __attribute__((always_inline)) void fw_paint(uint32_t sp, uint32_t window)
{
    for (volatile uint32_t *p = (volatile uint32_t *)(sp - window); p < (volatile uint32_t *)sp;
         ++p)
        *p = FW_PAINT;
}
static inline __attribute__((always_inline)) uint32_t fw_painted_use(uint32_t sp, uint32_t window)
{
    const volatile uint32_t *p = (const volatile uint32_t *)(sp - window);
    while (p < (const volatile uint32_t *)sp && *p == FW_PAINT)
        ++p;
    return sp - (uint32_t)(uintptr_t)p; /* == window: the window was too small */
}
#define FW_STACK_BEGIN(window)                                                                     \
    const uint32_t fw_sp0 = fw_sp();                                                               \
    fw_paint(fw_sp0, window)
#define FW_STACK_END(window) fw_painted_use(fw_sp0, window)
#else
#define FW_STACK_BEGIN(window) (void)0
#define FW_STACK_END(window) 0u
#endif

#if !defined(FW_HOST)
#define SYST_CSR (*(volatile uint32_t *)0xE000E010u)
#define SYST_RVR (*(volatile uint32_t *)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t *)0xE000E018u)
static uint32_t fw_now(void)
{
    return SYST_CVR;
}
/* Counts from c0 to c1 of the down-counter, across at most one reload. */
static uint32_t fw_elapsed(uint32_t c0, uint32_t c1)
{
    return c0 >= c1 ? c0 - c1 : c0 + (SYST_RVR + 1u) - c1;
}
#else
static uint32_t fw_now(void)
{
    return 0u;
}
static uint32_t fw_elapsed(uint32_t c0, uint32_t c1)
{
    return c0 - c1;
}
#endif

static int fw_init(void)
{
    fw_tick_period = cpg_tstep_from_us(FW_TICK_US);
#if FW_INIT
    const cpg_controller_def def = fw_def();
    FW_STACK_BEGIN(FW_STACK_WINDOW);
    const cpg_status s =
        cpg_controller_init(&fw_ctl, &def, fw_storage, sizeof fw_storage / sizeof fw_storage[0]);
#else
    FW_STACK_BEGIN(FW_STACK_WINDOW);
    const cpg_status s = cpg_controller_restore(&fw_ctl, &fw_image);
#endif
    fw_stack_init = FW_STACK_END(FW_STACK_WINDOW);
    return (int)s;
}

/* The body of the 1 kHz interrupt. */
static void fw_tick(void)
{
    if (fw_done)
        return;
    cpg_sensors in;
    const hal_status se = hal_read_encoders(in.q, in.qd);
    const hal_status sc = hal_read_foot_switches(in.contact);
    if (se == HAL_END || sc == HAL_END)
    {
        fw_done = true;
        return;
    }
    if (se != HAL_OK || sc != HAL_OK)
    {
        hal_safe_stop(HAL_STOP_SENSOR);
        fw_done = true;
        return;
    }
    cpg_output out;
    FW_STACK_BEGIN(FW_STACK_WINDOW / 4u);
    const uint32_t c0 = fw_now();
    const cpg_status s = cpg_controller_tick_ts(&fw_ctl, &in, fw_tick_period, &out);
    const uint32_t c1 = fw_now();
    const uint32_t used = FW_STACK_END(FW_STACK_WINDOW / 4u);
    if (used > fw_stack_tick)
        fw_stack_tick = used;
    if (s != CPG_OK)
    {
        hal_safe_stop(HAL_STOP_CONTROLLER);
        fw_done = true;
        return;
    }
    hal_write_torques(out.torque);
    const uint32_t counts = fw_elapsed(c0, c1); /* a tick is far below one period */
    ++fw_ticks;
    fw_count_sum += counts;
    if (counts > fw_count_max)
        fw_count_max = counts;
}

#if !defined(FW_HOST)
void SysTick_Handler(void);
void SysTick_Handler(void)
{
    fw_tick();
}

/* SysTick counts taken by a loop of 2 * n instructions (subs + bne). */
static uint32_t fw_calibrate(uint32_t n)
{
    const uint32_t c0 = fw_now();
    __asm__ volatile(FW_LOOP_ASM : "+l"(n) : : "cc");
    return fw_elapsed(c0, fw_now());
}
#endif

int main(void)
{
    hal_init();
    const int st = fw_init();
    uint32_t info[4] = {FW_N_BASIS, FW_LEARN, (uint32_t)cpg_is_fixed_point(),
                        (uint32_t)sizeof(cpg_controller) + FW_STORAGE_BYTES};
    hal_log_values("MODEL n_basis learn fixed ram_bytes", info, 4);
    if (st != 0)
    {
        hal_log("INIT_FAILED");
        hal_exit(1);
    }
#if defined(FW_HOST)
    while (!fw_done)
        fw_tick();
#else
    SYST_RVR = FW_SYSCLK_HZ / FW_TICK_HZ - 1u;
    SYST_CVR = 0u;
    SYST_CSR = 5u; /* processor clock, no interrupt yet: calibrate first */
    while (SYST_CVR == 0u)
        ; /* first reload */
    const uint32_t empty = fw_calibrate(1u);
    const uint32_t loop = fw_calibrate(20000u);
    SYST_CVR = 0u;
    SYST_CSR = 7u; /* processor clock, interrupt, enable */
    while (!fw_done)
        __asm__ volatile("wfi");
    SYST_CSR = 0u;
    /* instructions = counts * 40000 / (loop - empty) (the loop is 40000 instructions) */
    const uint32_t per = loop - empty;
    const uint64_t mean_x10 = fw_ticks ? (fw_count_sum * 400000u) / ((uint64_t)per * fw_ticks) : 0u;
    uint32_t stats[6] = {fw_ticks,
                         (uint32_t)(mean_x10 / 10u),
                         (uint32_t)(((uint64_t)fw_count_max * 40000u + per - 1u) / per),
                         (uint32_t)(40000u / per),
                         per,
                         empty};
    hal_log_values("STATS ticks insn_mean insn_max insn_per_count loop_counts empty_counts", stats,
                   6);
    /* painted bytes below the caller's stack pointer (8192 / 2048: the window was too small) */
    const uint32_t stack[2] = {fw_stack_init, fw_stack_tick};
    hal_log_values("STACK init_bytes tick_max_bytes", stack, 2);
#endif
    hal_exit(0);
    return 0;
}
