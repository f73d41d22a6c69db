// SPDX-License-Identifier: Apache-2.0
/* Scalar functions that are not inline. The float build has its own sin,
 * cos and exp at the end of this file (scalar.h says why). The fixed build implements its
 * transcendentals with integer arithmetic only (no libm, no soft-float):
 *
 *   sin, cos  quarter-wave table of 257 entries in Q24 with linear
 *             interpolation (14-bit fraction) on a binary angle (2^32 per
 *             turn); interpolation error <= (pi/512)^2 / 8 = 4.7e-6, plus the
 *             rounding to Q16.16. Measured over 2^22 angles in [-8 pi, 8 pi):
 *             max error 0.82 LSB (1.25e-5). The angle reduction adds
 *             7.3e-10 |x| rad. 32-bit multiplies only (fast on Cortex-M0).
 *   exp       exp(x) = 2^n 2^f with x log2(e) in Q20, 2^f from a 257-entry Q28
 *             table with linear interpolation (relative error <= 1.9e-6),
 *             rounded to Q16.16. Measured for x in [-12, 10.39]: max error
 *             1/2 LSB + 8e-6 relative (for x <= 0, the kernels: 1 LSB).
 *   sqrt      bit-by-bit integer square root of x * 2^16, correctly rounded.
 *   log       x = m 2^e with m in [1/sqrt2, sqrt2), ln m = 2 atanh((m-1)/(m+1))
 *             by its series to s^9 (truncation < 1e-9), in Q30; max error 1 LSB.
 *   acos      acos x = 2 asin(sqrt((1 - x) / 2)) for x >= 0 (pi minus that of
 *             -x for x < 0); asin by bisection of the Q24 sine (30 steps);
 *             max error 1 LSB. Used only at init (kernel window).
 * tests/c/test_scalar.c checks each bound against libm. */
#define CPG_SCALAR_WRAP_IMPL /* the float build's cpg_wrap_2pi_general is defined here */
#include "cpg/scalar.h"

#if defined(CPG_FIXED_POINT)

#include <string.h>

/* sin(i pi / 512) * 2^24, i = 0..256 (a quarter wave):
 * [round(math.sin(i * math.pi / 512) * 2**24) for i in range(257)] */
static const int32_t sin_q24[257] = {
    0,        102943,   205882,   308814,   411733,   514638,   617523,   720384,   823219,
    926023,   1028791,  1131521,  1234209,  1336849,  1439440,  1541976,  1644455,  1746871,
    1849222,  1951503,  2053710,  2155841,  2257890,  2359854,  2461729,  2563511,  2665197,
    2766783,  2868265,  2969638,  3070900,  3172046,  3273072,  3373976,  3474752,  3575398,
    3675909,  3776281,  3876512,  3976596,  4076531,  4176312,  4275936,  4375399,  4474698,
    4573827,  4672785,  4771567,  4870169,  4968587,  5066819,  5164860,  5262706,  5360355,
    5457801,  5555042,  5652074,  5748893,  5845495,  5941878,  6038037,  6133968,  6229669,
    6325135,  6420363,  6515349,  6610090,  6704582,  6798821,  6892805,  6986529,  7079990,
    7173184,  7266109,  7358759,  7451133,  7543226,  7635036,  7726557,  7817788,  7908725,
    7999364,  8089701,  8179734,  8269459,  8358873,  8447972,  8536753,  8625213,  8713348,
    8801154,  8888630,  8975771,  9062573,  9149035,  9235152,  9320922,  9406340,  9491405,
    9576112,  9660458,  9744441,  9828057,  9911303,  9994176,  10076672, 10158790, 10240524,
    10321873, 10402834, 10483403, 10563577, 10643353, 10722729, 10801701, 10880266, 10958422,
    11036165, 11113493, 11190402, 11266890, 11342953, 11418590, 11493797, 11568571, 11642909,
    11716809, 11790268, 11863283, 11935852, 12007971, 12079638, 12150850, 12221604, 12291899,
    12361731, 12431097, 12499995, 12568423, 12636378, 12703856, 12770857, 12837376, 12903413,
    12968963, 13034026, 13098597, 13162675, 13226258, 13289343, 13351928, 13414009, 13475586,
    13536656, 13597215, 13657263, 13716797, 13775814, 13834313, 13892291, 13949745, 14006675,
    14063077, 14118950, 14174291, 14229098, 14283370, 14337104, 14390298, 14442951, 14495059,
    14546622, 14597637, 14648103, 14698017, 14747378, 14796184, 14844432, 14892122, 14939251,
    14985817, 15031819, 15077256, 15122124, 15166424, 15210152, 15253308, 15295889, 15337895,
    15379323, 15420172, 15460440, 15500126, 15539229, 15577747, 15615678, 15653022, 15689776,
    15725939, 15761510, 15796488, 15830871, 15864658, 15897848, 15930439, 15962431, 15993821,
    16024610, 16054795, 16084375, 16113350, 16141719, 16169479, 16196631, 16223173, 16249104,
    16274424, 16299131, 16323224, 16346702, 16369565, 16391812, 16413442, 16434454, 16454846,
    16474620, 16493773, 16512305, 16530216, 16547504, 16564169, 16580211, 16595628, 16610420,
    16624588, 16638129, 16651044, 16663331, 16674992, 16686025, 16696429, 16706205, 16715352,
    16723869, 16731757, 16739015, 16745643, 16751640, 16757007, 16761743, 16765847, 16769321,
    16772163, 16774374, 16775953, 16776900, 16777216};

/* 2^(i / 256) * 2^28, i = 0..256:
 * [round(2 ** (i / 256) * 2**28) for i in range(257)] */
static const uint32_t exp2_q28[257] = {
    268435456u, 269163258u, 269893034u, 270624788u, 271358526u, 272094254u, 272831976u, 273571699u,
    274313427u, 275057166u, 275802922u, 276550699u, 277300504u, 278052342u, 278806219u, 279562139u,
    280320109u, 281080134u, 281842219u, 282606371u, 283372595u, 284140896u, 284911280u, 285683753u,
    286458320u, 287234987u, 288013760u, 288794645u, 289577647u, 290362771u, 291150025u, 291939412u,
    292730940u, 293524615u, 294320441u, 295118424u, 295918571u, 296720888u, 297525380u, 298332053u,
    299140913u, 299951967u, 300765219u, 301580676u, 302398344u, 303218229u, 304040337u, 304864674u,
    305691246u, 306520060u, 307351120u, 308184433u, 309020006u, 309857844u, 310697954u, 311540342u,
    312385013u, 313231975u, 314081233u, 314932793u, 315786663u, 316642847u, 317501353u, 318362187u,
    319225354u, 320090862u, 320958716u, 321828924u, 322701490u, 323576423u, 324453728u, 325333411u,
    326215479u, 327099939u, 327986797u, 328876059u, 329767733u, 330661824u, 331558339u, 332457285u,
    333358668u, 334262495u, 335168773u, 336077507u, 336988706u, 337902375u, 338818521u, 339737152u,
    340658272u, 341581891u, 342508013u, 343436647u, 344367798u, 345301474u, 346237681u, 347176426u,
    348117717u, 349061560u, 350007962u, 350956930u, 351908471u, 352862591u, 353819299u, 354778600u,
    355740503u, 356705013u, 357672138u, 358641886u, 359614263u, 360589276u, 361566933u, 362547240u,
    363530205u, 364515836u, 365504138u, 366495121u, 367488790u, 368485153u, 369484217u, 370485991u,
    371490480u, 372497693u, 373507637u, 374520319u, 375535746u, 376553927u, 377574868u, 378598578u,
    379625062u, 380654330u, 381686389u, 382721246u, 383758908u, 384799384u, 385842681u, 386888807u,
    387937769u, 388989575u, 390044233u, 391101750u, 392162134u, 393225394u, 394291536u, 395360569u,
    396432500u, 397507337u, 398585089u, 399665763u, 400749367u, 401835909u, 402925396u, 404017838u,
    405113241u, 406211615u, 407312966u, 408417304u, 409524635u, 410634969u, 411748314u, 412864676u,
    413984066u, 415106491u, 416231959u, 417360478u, 418492057u, 419626704u, 420764428u, 421905236u,
    423049137u, 424196139u, 425346252u, 426499482u, 427655840u, 428815332u, 429977969u, 431143757u,
    432312707u, 433484825u, 434660122u, 435838605u, 437020283u, 438205166u, 439393260u, 440584576u,
    441779122u, 442976907u, 444177939u, 445382228u, 446589781u, 447800609u, 449014720u, 450232122u,
    451452825u, 452676838u, 453904170u, 455134829u, 456368824u, 457606166u, 458846862u, 460090922u,
    461338355u, 462589170u, 463843377u, 465100984u, 466362000u, 467626436u, 468894300u, 470165601u,
    471440350u, 472718554u, 474000224u, 475285369u, 476573998u, 477866122u, 479161748u, 480460887u,
    481763549u, 483069742u, 484379477u, 485692763u, 487009610u, 488330027u, 489654024u, 490981611u,
    492312797u, 493647592u, 494986007u, 496328050u, 497673732u, 499023062u, 500376051u, 501732708u,
    503093043u, 504457067u, 505824789u, 507196219u, 508571368u, 509950244u, 511332860u, 512719224u,
    514109347u, 515503238u, 516900910u, 518302370u, 519707630u, 521116701u, 522529591u, 523946313u,
    525366875u, 526791290u, 528219566u, 529651714u, 531087746u, 532527671u, 533971500u, 535419243u,
    536870912u};

/* Binary angle of x (2^32 per turn, modulo one turn): floor(x_raw K / 2^16)
 * with K = 2^32 / (2 pi) in Q16 = 683565276, from 32-bit products only:
 * K = Kh 2^16 + Kl and x = xh 2^16 + xl give x Kh + xh Kl + (xl Kl >> 16). */
static uint32_t fixed_bam(cpg_scalar x)
{
    const uint32_t kh = 10430u, kl = 24796u;
    const int32_t xh = x >> 16;
    const uint32_t xl = (uint32_t)x & 0xFFFFu;
    return (uint32_t)x * kh + (uint32_t)(xh * (int32_t)kl) + ((xl * kl) >> 16);
}

/* sin of a binary angle, Q24. */
static int32_t fixed_sin_bam(uint32_t u)
{
    const uint32_t quadrant = u >> 30;
    uint32_t p = u & 0x3FFFFFFFu;
    if (quadrant & 1u)
        p = 0x40000000u - p; /* mirror: sin(pi/2 + t) = sin(pi/2 - t) */
    const uint32_t idx = p >> 22;
    int32_t v;
    if (idx >= 256u)
    {
        v = sin_q24[256];
    }
    else
    {
        /* 14-bit fraction: the step (< 2^17) times it stays below 2^31 */
        const int32_t fr = (int32_t)((p >> 8) & 0x3FFFu);
        v = sin_q24[idx] + (((sin_q24[idx + 1u] - sin_q24[idx]) * fr) >> 14);
    }
    return (quadrant & 2u) ? -v : v;
}

static cpg_scalar fixed_q30_to_q16(int64_t v)
{
    return cpg_sat64((v + (1 << 13)) >> 14);
}

cpg_scalar cpg_sin(cpg_scalar x)
{
    return (fixed_sin_bam(fixed_bam(x)) + 128) >> 8;
}

cpg_scalar cpg_cos(cpg_scalar x)
{
    return (fixed_sin_bam(fixed_bam(x) + 0x40000000u) + 128) >> 8;
}

void cpg_sincos(cpg_scalar x, cpg_scalar *s, cpg_scalar *c)
{
    const uint32_t u = fixed_bam(x); /* one angle reduction for both */
    *s = (fixed_sin_bam(u) + 128) >> 8;
    *c = (fixed_sin_bam(u + 0x40000000u) + 128) >> 8;
}

cpg_scalar cpg_exp(cpg_scalar x)
{
    /* x log2(e) in Q20 (saturates only where exp does); constant error 3e-7 */
    const int32_t y = cpg_mul(x, 1512775); /* = cpg_mul_shift(x, 1512775, 16) */
    const int n = (int)(y >> 20);          /* floor */
    if (n >= 15)
        return CPG_SCALAR_MAX; /* exp(x) >= 32768 */
    if (n < -19)
        return 0; /* below 2^-19 (1/8 LSB), rounds to 0; keeps the shift below 32 */
    const uint32_t f = (uint32_t)y & 0xFFFFFu; /* fraction of y, Q20 */
    const uint32_t idx = f >> 12, fr = (f >> 1) & 0x7FFu;
    /* the step (< 2^21) times an 11-bit fraction fits 32 bits */
    const uint32_t v = exp2_q28[idx] + (((exp2_q28[idx + 1u] - exp2_q28[idx]) * fr) >> 11);
    const int s = 12 - n; /* Q28 * 2^n -> Q16 */
    if (s <= 0)
        return cpg_sat64((int64_t)v * ((int64_t)1 << -s));
    return (cpg_scalar)((v + (1u << (s - 1))) >> s);
}

/* floor(sqrt(v)), bit by bit (32 bounded steps). */
static uint64_t fixed_isqrt64(uint64_t v)
{
    uint64_t r = 0;
    uint64_t bit = (uint64_t)1 << 62;
    while (bit > v)
        bit >>= 2;
    while (bit != 0)
    {
        if (v >= r + bit)
        {
            v -= r + bit;
            r = (r >> 1) + bit;
        }
        else
        {
            r >>= 1;
        }
        bit >>= 2;
    }
    return r;
}

cpg_scalar cpg_sqrt(cpg_scalar x)
{
    if (x <= 0)
        return 0;
    const uint64_t v = (uint64_t)x << 16;
    uint64_t r = fixed_isqrt64(v);
    if (v - r * r > r) /* v >= (r + 1/2)^2: round up */
        ++r;
    return (cpg_scalar)r;
}

/* Position of the highest set bit of v > 0. */
static int fixed_msb(uint32_t v)
{
    int p = 0;
    for (int s = 16; s > 0; s >>= 1)
        if (v >> s)
        {
            v >>= s;
            p += s;
        }
    return p;
}

cpg_scalar cpg_log(cpg_scalar x)
{
    if (x <= 0)
        return CPG_SCALAR_MIN;
    const int p = fixed_msb((uint32_t)x);
    int64_t m = (int64_t)x << (30 - p); /* [1, 2) in Q30 */
    int e = p - 16;
    if (m > 1518500250) /* sqrt(2) in Q30 */
    {
        m >>= 1;
        ++e;
    }
    const int64_t one = (int64_t)1 << 30;
    const int64_t s = ((m - one) * one) / (m + one); /* |s| <= 0.1716, Q30 */
    const int64_t s2 = (s * s) >> 30;
    /* 2 (s + s^3/3 + s^5/5 + s^7/7 + s^9/9), Horner in Q30 */
    int64_t acc = one / 9;
    acc = one / 7 + ((acc * s2) >> 30);
    acc = one / 5 + ((acc * s2) >> 30);
    acc = one / 3 + ((acc * s2) >> 30);
    acc = one + ((acc * s2) >> 30);
    const int64_t ln_m = 2 * ((acc * s) >> 30);
    const int64_t ln2_q30 = 744261118;
    return fixed_q30_to_q16((int64_t)e * ln2_q30 + ln_m);
}

/* acos(x) for x in [0, 1] as a binary angle: 2 asin(sqrt((1 - x) / 2)). */
static uint32_t fixed_acos_bam(cpg_scalar x)
{
    const uint64_t one_mx = (uint64_t)(CPG_ONE_RAW - x);    /* (1 - x) in Q16 */
    const int64_t s = (int64_t)fixed_isqrt64(one_mx << 31); /* sqrt((1-x)/2) in Q24 */
    uint32_t lo = 0, hi = 0x20000000u;                      /* asin(s) in [0, pi/4] */
    for (int i = 0; i < 30; ++i)
    {
        const uint32_t mid = lo + ((hi - lo) >> 1);
        if ((int64_t)fixed_sin_bam(mid) < s)
            lo = mid;
        else
            hi = mid;
    }
    return 2u * lo;
}

cpg_scalar cpg_acos(cpg_scalar x)
{
    const cpg_scalar c = cpg_clamp(x, -CPG_ONE_RAW, CPG_ONE_RAW);
    uint32_t u = fixed_acos_bam(c >= 0 ? c : -c);
    if (c < 0)
        u = 0x80000000u - u; /* acos(-x) = pi - acos(x) */
    const uint64_t two_pi_q29 = 3373259426u;
    return (cpg_scalar)(((uint64_t)u * two_pi_q29 + ((uint64_t)1 << 44)) >> 45);
}

#if defined(CPG_SCALAR_SPLIT_MULDIV)
/* (u1 2^32 + u0) / v for u1 < v: long division in base 2^16 with two 32/16
 * quotient digits (Knuth's algorithm D as in Hacker's Delight, divlu), so
 * that the work is two 32-bit library divisions instead of 32 shift steps. */
static uint32_t fixed_divlu(uint32_t u1, uint32_t u0, uint32_t v)
{
    const uint32_t b = 65536u;
    const int s = 31 - fixed_msb(v); /* normalise: top bit of v set */
    v <<= s;
    const uint32_t vn1 = v >> 16, vn0 = v & 0xFFFFu;
    const uint32_t un32 = (s == 0) ? u1 : (u1 << s) | (u0 >> (32 - s));
    const uint32_t un10 = u0 << s;
    const uint32_t un1 = un10 >> 16, un0 = un10 & 0xFFFFu;
    uint32_t q1 = un32 / vn1, rhat = un32 - q1 * vn1;
    while (q1 >= b || q1 * vn0 > b * rhat + un1) /* at most twice */
    {
        --q1;
        rhat += vn1;
        if (rhat >= b)
            break;
    }
    const uint32_t un21 = un32 * b + un1 - q1 * v;
    uint32_t q0 = un21 / vn1;
    rhat = un21 - q0 * vn1;
    while (q0 >= b || q0 * vn0 > b * rhat + un0)
    {
        --q0;
        rhat += vn1;
        if (rhat >= b)
            break;
    }
    return q1 * b + q0;
}

cpg_scalar cpg_fixed_mul_general(cpg_scalar a, cpg_scalar b)
{
    /* On magnitudes, all in 32 bits: |a b| = Ah Bh 2^32 + (Ah Bl + Al Bh) 2^16 +
     * Al Bl; the rounding constant 2^15 (2^15 - 1 for a negative product)
     * reproduces floor((a b + 2^15) / 2^16) exactly. */
    const bool neg = (a < 0) != (b < 0);
    const uint32_t ua = a < 0 ? 0u - (uint32_t)a : (uint32_t)a;
    const uint32_t ub = b < 0 ? 0u - (uint32_t)b : (uint32_t)b;
    const uint32_t ah = ua >> 16, al = ua & 0xFFFFu, bh = ub >> 16, bl = ub & 0xFFFFu;
    const uint32_t hh = ah * bh;
    if (hh >= 0x8000u)
        return neg ? CPG_SCALAR_MIN : CPG_SCALAR_MAX;
    /* The sum is floor((|a b| + h) / 2^16) with h <= 2^30 and never wraps 32
     * bits: with ah, bh >= 1, ah + bh <= hh + 1 <= 2^15, so |a b| <= hh 2^32 +
     * (ah + bh)(2^16 - 1) 2^16 + (2^16 - 1)^2 <= 2^48 - 2^31 (with ah or bh = 0,
     * |a b| < 2^31 2^16); each partial product is below 2^31. */
    const uint32_t r =
        (hh << 16) + ((al * bl + (neg ? 0x7FFFu : 0x8000u)) >> 16) + ah * bl + al * bh;
    if (r > 0x7FFFFFFFu)
        return neg ? CPG_SCALAR_MIN : CPG_SCALAR_MAX;
    return neg ? -(cpg_scalar)r : (cpg_scalar)r;
}

cpg_scalar cpg_fixed_div64(int64_t n, uint32_t d)
{
    const bool neg = n < 0;
    const uint64_t un = neg ? (uint64_t)(-n) : (uint64_t)n;
    const uint32_t u1 = (uint32_t)(un >> 32), u0 = (uint32_t)un;
    if (u1 >= d)
        return neg ? CPG_SCALAR_MIN : CPG_SCALAR_MAX; /* quotient >= 2^32 */
    const uint32_t q = (u1 == 0u) ? u0 / d : fixed_divlu(u1, u0, d);
    return cpg_sat64(neg ? -(int64_t)q : (int64_t)q);
}
#endif

cpg_scalar cpg_fixed_from_float(float x)
{
    uint32_t u;
    memcpy(&u, &x, sizeof u);
    const bool neg = (u >> 31) != 0;
    const int e = (int)((u >> 23) & 0xFFu);
    if (e == 0xFF && (u & 0x7FFFFFu) != 0)
        return 0; /* NaN */
    if (e == 0)
        return 0; /* zero or subnormal, far below one LSB */
    const int64_t m = (int64_t)((u & 0x7FFFFFu) | 0x800000u);
    const int shift = e - 134; /* value * 2^16 = m * 2^(e - 127 - 23 + 16) */
    int64_t r;
    if (shift >= 8)
        r = (int64_t)CPG_SCALAR_MAX + 1; /* >= 2^31: saturates below */
    else if (shift >= 0)
        r = m << shift;
    else if (shift < -25)
        r = 0;
    else
        r = (m + ((int64_t)1 << (-shift - 1))) >> -shift; /* ties away from zero */
    return cpg_sat64(neg ? -r : r);
}

float cpg_fixed_to_float(cpg_scalar a)
{
    float f = 0.0f;
    if (a == 0)
        return f;
    const uint32_t sign = a < 0 ? 0x80000000u : 0u;
    uint32_t mag = a < 0 ? (uint32_t)(-(int64_t)a) : (uint32_t)a;
    int p = fixed_msb(mag);
    uint32_t mant;
    if (p <= 23)
    {
        mant = mag << (23 - p);
    }
    else
    {
        const int s = p - 23;
        const uint32_t rem = mag & ((1u << s) - 1u), half = 1u << (s - 1);
        mant = mag >> s;
        if (rem > half || (rem == half && (mant & 1u)))
            ++mant; /* round to nearest even, as a float conversion does */
        if (mant >> 24)
        {
            mant >>= 1;
            ++p;
        }
    }
    const uint32_t bits = sign | ((uint32_t)(p + 127 - 16) << 23) | (mant & 0x7FFFFFu);
    memcpy(&f, &bits, sizeof f);
    return f;
}

#else /* float */

#include <string.h>

/* Float sin, cos, exp (scalar.h says why not libm's). Polynomials fitted for
 * this file (Lawson's iteration toward minimax relative error, float64, then
 * rounded to float):
 *   sin r = r + r^3 S(r^2), cos r = 1 - r^2/2 + r^4 C(r^2) on |r| <= pi/4:
 *     fit error of S 1.2e-7 relative (times r^2 <= 0.62 in the result),
 *     of C 4.9e-8; the quadrant q = nearest(x 2/pi) and
 *     r = x - q pi/2 in three parts (the first two exact for |q| < 2^10).
 *   exp x = 2^n e^r, n = nearest(x / ln 2), r = x - n ln 2 in two parts
 *     (|r| <= ln2/2), e^r = 1 + r + r^2 P(r): fit error of P 1.2e-7
 *     relative, times r^2/2 <= 0.06 in the result.
 * Measured against float64 libm by tests/c/test_scalar.c: sin/cos <= 2e-7
 * absolute on [-8 pi, 8 pi], exp <= 2 ulp. */
void cpg_sincos(cpg_scalar x, cpg_scalar *s, cpg_scalar *c)
{
    if (!(fabsf(x) <= 1024.0f))
        x = cpg_wrap_2pi(x); /* large |x| (NaN stays NaN): fmodf is exact */
    if (x != x)
    {
        *s = x;
        *c = x;
        return;
    }
    const float t = x * 0.636619772f; /* 2/pi */
    const int q = (int)(t >= 0.0f ? t + 0.5f : t - 0.5f);
    const float fq = (float)q;
    /* pi/2 = 1.5703125 + 4.837512969970703125e-4 + 7.549789948768648e-8 */
    float r = x - fq * 1.5703125f;
    r = r - fq * 4.837512969970703125e-4f;
    r = r - fq * 7.549789948768648e-8f;
    const float z = r * r;
    const float sn =
        r +
        r * z * (-0.166666641831398f + z * (0.008332745172083378f + z * -0.00019587359565775841f));
    const float cs =
        1.0f - 0.5f * z +
        z * z * (0.0416666641831398f + z * (-0.0013888301327824593f + z * 2.4547607608838007e-05f));
    switch ((unsigned)q & 3u)
    {
    case 0u:
        *s = sn;
        *c = cs;
        break;
    case 1u:
        *s = cs;
        *c = -sn;
        break;
    case 2u:
        *s = -sn;
        *c = -cs;
        break;
    default:
        *s = -cs;
        *c = sn;
        break;
    }
}

/* 2^n for n in [-126, 127], from its bits. */
static float float_pow2(int n)
{
    const uint32_t bits = (uint32_t)(n + 127) << 23;
    float f;
    memcpy(&f, &bits, sizeof f);
    return f;
}

cpg_scalar cpg_exp(cpg_scalar x)
{
    if (!(x <= 88.72f))
        return x > 0.0f ? (float)INFINITY : x; /* overflow; NaN stays NaN */
    if (x < -103.98f)
        return 0.0f;
    const float t = x * 1.44269504f; /* log2(e) */
    const int n = (int)(t >= 0.0f ? t + 0.5f : t - 0.5f);
    const float fn = (float)n;
    /* ln 2 = 0.693359375 - 2.12194440e-4 (the first part exact times n) */
    float r = x - fn * 0.693359375f;
    r = r + fn * 2.12194440e-4f;
    const float p =
        0.5f +
        r * (0.16666577756404877f +
             r * (0.04166685417294502f + r * (0.008363140746951103f + r * 0.0013901269994676113f)));
    const float e = 1.0f + r + r * r * p;
    if (n < -126)
        return e * float_pow2(n + 64) * float_pow2(-64); /* subnormal result */
    return e * float_pow2(n);
}

#endif
