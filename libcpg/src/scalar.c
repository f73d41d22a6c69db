/* Scalar functions that are not inline. The float build uses libm through
 * scalar.h and needs nothing here. The fixed build implements its
 * transcendentals with integer arithmetic only (no libm, no soft-float):
 *
 *   sin, cos  quarter-wave table of 257 entries in Q30 with linear
 *             interpolation on a binary angle (2^32 per turn); interpolation
 *             error <= (pi/512)^2 / 8 = 4.7e-6, plus the rounding to Q16.16.
 *             Measured over 2^22 angles in [-8 pi, 8 pi): max error 1 LSB
 *             (1.5e-5). The angle reduction adds 7.3e-10 |x| rad.
 *   exp       exp(x) = 2^n 2^f, 2^f from a 257-entry Q30 table with linear
 *             interpolation (relative error <= 1.9e-6), rounded to Q16.16.
 *             Measured for x in [-12, 10.39]: max error 1 LSB + 2e-6 relative.
 *   sqrt      bit-by-bit integer square root of x * 2^16, correctly rounded.
 *   log       x = m 2^e with m in [1/sqrt2, sqrt2), ln m = 2 atanh((m-1)/(m+1))
 *             by its series to s^9 (truncation < 1e-9), in Q30; max error 1 LSB.
 *   acos      acos x = 2 asin(sqrt((1 - x) / 2)) for x >= 0 (pi minus that of
 *             -x for x < 0); asin by bisection of the Q30 sine (30 steps);
 *             max error 1 LSB. Used only at init (kernel window).
 * tests/c/test_scalar.c checks each bound against libm. */
#include "cpg/scalar.h"

#if defined(CPG_FIXED_POINT)

#include <string.h>

/* sin(i pi / 512) * 2^30, i = 0..256 (a quarter wave):
 * [round(math.sin(i * math.pi / 512) * 2**30) for i in range(257)] */
static const int32_t sin_q30[257] = {
    0, 6588356, 13176464, 19764076, 26350943, 32936819,
    39521455, 46104602, 52686014, 59265442, 65842639, 72417357,
    78989349, 85558366, 92124163, 98686491, 105245103, 111799753,
    118350194, 124896179, 131437462, 137973796, 144504935, 151030634,
    157550647, 164064728, 170572633, 177074115, 183568930, 190056834,
    196537583, 203010932, 209476638, 215934457, 222384147, 228825464,
    235258165, 241682010, 248096755, 254502159, 260897982, 267283981,
    273659918, 280025552, 286380643, 292724951, 299058239, 305380268,
    311690799, 317989595, 324276419, 330551034, 336813204, 343062693,
    349299266, 355522689, 361732726, 367929144, 374111709, 380280190,
    386434353, 392573967, 398698801, 404808624, 410903207, 416982319,
    423045732, 429093217, 435124548, 441139496, 447137835, 453119340,
    459083786, 465030947, 470960600, 476872522, 482766489, 488642281,
    494499676, 500338453, 506158392, 511959275, 517740883, 523502998,
    529245404, 534967884, 540670223, 546352205, 552013618, 557654248,
    563273883, 568872310, 574449320, 580004702, 585538248, 591049748,
    596538995, 602005783, 607449906, 612871159, 618269338, 623644239,
    628995660, 634323400, 639627258, 644907034, 650162530, 655393548,
    660599890, 665781362, 670937767, 676068911, 681174602, 686254647,
    691308855, 696337036, 701339000, 706314559, 711263525, 716185713,
    721080937, 725949013, 730789757, 735602987, 740388522, 745146182,
    749875788, 754577161, 759250125, 763894504, 768510122, 773096806,
    777654384, 782182683, 786681534, 791150767, 795590213, 799999706,
    804379079, 808728167, 813046808, 817334838, 821592095, 825818421,
    830013654, 834177638, 838310216, 842411232, 846480531, 850517961,
    854523370, 858496606, 862437520, 866345964, 870221790, 874064853,
    877875009, 881652112, 885396022, 889106597, 892783698, 896427186,
    900036924, 903612776, 907154608, 910662286, 914135678, 917574653,
    920979082, 924348837, 927683790, 930983817, 934248793, 937478595,
    940673101, 943832191, 946955747, 950043650, 953095785, 956112036,
    959092290, 962036435, 964944360, 967815955, 970651112, 973449725,
    976211688, 978936898, 981625251, 984276646, 986890984, 989468165,
    992008094, 994510675, 996975812, 999403415, 1001793390, 1004145648,
    1006460100, 1008736660, 1010975242, 1013175761, 1015338134, 1017462281,
    1019548121, 1021595575, 1023604567, 1025575020, 1027506862, 1029400018,
    1031254418, 1033069992, 1034846671, 1036584389, 1038283080, 1039942680,
    1041563127, 1043144360, 1044686319, 1046188946, 1047652185, 1049075980,
    1050460278, 1051805027, 1053110176, 1054375676, 1055601479, 1056787540,
    1057933813, 1059040255, 1060106826, 1061133483, 1062120190, 1063066909,
    1063973603, 1064840240, 1065666786, 1066453210, 1067199483, 1067905576,
    1068571464, 1069197120, 1069782521, 1070327646, 1070832474, 1071296985,
    1071721163, 1072104991, 1072448455, 1072751542, 1073014240, 1073236540,
    1073418433, 1073559913, 1073660973, 1073721611, 1073741824
};

/* 2^(i / 256) * 2^30, i = 0..256:
 * [round(2 ** (i / 256) * 2**30) for i in range(257)] */
static const uint32_t exp2_q30[257] = {
    1073741824u, 1076653033u, 1079572136u, 1082499153u, 1085434106u, 1088377016u,
    1091327906u, 1094286796u, 1097253708u, 1100228665u, 1103211687u, 1106202798u,
    1109202018u, 1112209370u, 1115224875u, 1118248556u, 1121280436u, 1124320536u,
    1127368878u, 1130425485u, 1133490379u, 1136563583u, 1139645120u, 1142735011u,
    1145833280u, 1148939949u, 1152055042u, 1155178580u, 1158310587u, 1161451085u,
    1164600099u, 1167757650u, 1170923762u, 1174098458u, 1177281762u, 1180473697u,
    1183674286u, 1186883552u, 1190101520u, 1193328213u, 1196563654u, 1199807867u,
    1203060876u, 1206322705u, 1209593378u, 1212872918u, 1216161350u, 1219458698u,
    1222764986u, 1226080238u, 1229404479u, 1232737732u, 1236080024u, 1239431376u,
    1242791816u, 1246161366u, 1249540052u, 1252927899u, 1256324931u, 1259731174u,
    1263146652u, 1266571390u, 1270005413u, 1273448747u, 1276901417u, 1280363448u,
    1283834865u, 1287315695u, 1290805962u, 1294305692u, 1297814910u, 1301333643u,
    1304861917u, 1308399756u, 1311947188u, 1315504238u, 1319070932u, 1322647296u,
    1326233356u, 1329829140u, 1333434672u, 1337049980u, 1340675091u, 1344310030u,
    1347954824u, 1351609500u, 1355274085u, 1358948606u, 1362633090u, 1366327563u,
    1370032052u, 1373746586u, 1377471191u, 1381205894u, 1384950723u, 1388705706u,
    1392470869u, 1396246240u, 1400031848u, 1403827719u, 1407633882u, 1411450365u,
    1415277195u, 1419114401u, 1422962010u, 1426820052u, 1430688553u, 1434567544u,
    1438457051u, 1442357104u, 1446267730u, 1450188960u, 1454120821u, 1458063343u,
    1462016553u, 1465980482u, 1469955159u, 1473940611u, 1477936870u, 1481943963u,
    1485961921u, 1489990772u, 1494030547u, 1498081275u, 1502142985u, 1506215708u,
    1510299473u, 1514394310u, 1518500250u, 1522617322u, 1526745556u, 1530884983u,
    1535035634u, 1539197537u, 1543370725u, 1547555228u, 1551751076u, 1555958300u,
    1560176931u, 1564406999u, 1568648537u, 1572901575u, 1577166143u, 1581442275u,
    1585730000u, 1590029350u, 1594340357u, 1598663052u, 1602997467u, 1607343634u,
    1611701585u, 1616071351u, 1620452965u, 1624846459u, 1629251865u, 1633669214u,
    1638098541u, 1642539877u, 1646993254u, 1651458706u, 1655936265u, 1660425963u,
    1664927835u, 1669441912u, 1673968228u, 1678506817u, 1683057710u, 1687620943u,
    1692196547u, 1696784557u, 1701385007u, 1705997930u, 1710623359u, 1715261330u,
    1719911875u, 1724575029u, 1729250827u, 1733939301u, 1738640488u, 1743354420u,
    1748081133u, 1752820662u, 1757573041u, 1762338305u, 1767116489u, 1771907628u,
    1776711757u, 1781528911u, 1786359126u, 1791202437u, 1796058879u, 1800928489u,
    1805811301u, 1810707353u, 1815616678u, 1820539314u, 1825475297u, 1830424663u,
    1835387448u, 1840363688u, 1845353420u, 1850356681u, 1855373507u, 1860403934u,
    1865448001u, 1870505744u, 1875577199u, 1880662405u, 1885761398u, 1890874216u,
    1896000896u, 1901141476u, 1906295993u, 1911464486u, 1916646992u, 1921843549u,
    1927054196u, 1932278970u, 1937517909u, 1942771053u, 1948038440u, 1953320108u,
    1958616096u, 1963926443u, 1969251188u, 1974590370u, 1979944027u, 1985312200u,
    1990694927u, 1996092249u, 2001504204u, 2006930832u, 2012372174u, 2017828268u,
    2023299156u, 2028784876u, 2034285470u, 2039800978u, 2045331439u, 2050876895u,
    2056437387u, 2062012954u, 2067603638u, 2073209480u, 2078830522u, 2084466803u,
    2090118366u, 2095785251u, 2101467502u, 2107165158u, 2112878262u, 2118606857u,
    2124350982u, 2130110682u, 2135885998u, 2141676973u, 2147483648u
};

/* Binary angle of x (2^32 per turn, modulo one turn): x_raw * 2^16 / (2 pi). */
static uint32_t fixed_bam(cpg_scalar x)
{
    const int64_t k = 683565276; /* 2^32 / (2 pi) in Q16, per Q16.16 unit */
    return (uint32_t)((uint64_t)((int64_t)x * k) >> 16);
}

/* sin of a binary angle, Q30. */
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
        v = sin_q30[256];
    }
    else
    {
        const int64_t fr = (int64_t)(p & 0x3FFFFFu);
        v = sin_q30[idx] + (int32_t)(((int64_t)(sin_q30[idx + 1u] - sin_q30[idx]) * fr) >> 22);
    }
    return (quadrant & 2u) ? -v : v;
}

static cpg_scalar fixed_q30_to_q16(int64_t v)
{
    return cpg_sat64((v + (1 << 13)) >> 14);
}

cpg_scalar cpg_sin(cpg_scalar x)
{
    return fixed_q30_to_q16(fixed_sin_bam(fixed_bam(x)));
}

cpg_scalar cpg_cos(cpg_scalar x)
{
    return fixed_q30_to_q16(fixed_sin_bam(fixed_bam(x) + 0x40000000u));
}

cpg_scalar cpg_exp(cpg_scalar x)
{
    const int64_t log2e_q30 = 1549082005;
    const int64_t y = (int64_t)x * log2e_q30; /* x log2(e) in Q46 */
    const int64_t n = y >> 46;                /* floor */
    if (n >= 15)
        return CPG_SCALAR_MAX; /* exp(x) >= 32768 */
    if (n < -32)
        return 0; /* below 2^-32, rounds to 0 */
    const uint32_t f = (uint32_t)((y >> 16) & 0x3FFFFFFF); /* fraction, Q30 */
    const uint32_t idx = f >> 22;
    const int64_t fr = (int64_t)(f & 0x3FFFFFu);
    const int64_t v =
        (int64_t)exp2_q30[idx] + ((((int64_t)exp2_q30[idx + 1u] - exp2_q30[idx]) * fr) >> 22);
    const int s = 14 - (int)n; /* Q30 * 2^n -> Q16: shift right by 14 - n, in [0, 46] */
    if (s == 0)
        return cpg_sat64(v);
    return cpg_sat64((v + ((int64_t)1 << (s - 1))) >> s);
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
    const uint64_t half_1mx = (uint64_t)(CPG_ONE_RAW - x); /* (1 - x) in Q16, times 2 */
    const int64_t s = (int64_t)fixed_isqrt64(half_1mx << 43); /* sqrt((1-x)/2) in Q30 */
    uint32_t lo = 0, hi = 0x20000000u; /* asin(s) in [0, pi/4] */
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

#else
typedef int cpg_scalar_c_not_empty; /* ISO C forbids an empty translation unit */
#endif
