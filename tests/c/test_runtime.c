/*
 * The fixed C runtime (derive/templates/c/frontwheel_runtime.h and frontwheel_inverse.h, with the numbers of
 * generated/frontwheel_trig.h) on its own, without the kernels: each function on both types against known values.
 *
 *   cc -std=c99 -pedantic -Wall -Wextra -Werror -O2 -ffp-contract=off -I derive/templates/c -I generated \
 *      tests/c/test_runtime.c -lm && ./a.out
 *
 * (tests/test_c_runtime.py builds it so at -O0 and -O2, with and without the target clones, FW_NO_CLONES, and as
 * the fast build, -DFW_FAST -ffp-contract=fast -fno-trapping-math.)  Prints a line for each check that fails and
 * exits 1 if any did; else prints the number of checks and exits 0.
 *
 * KNOWN holds the exact values at 40 digits (mpmath) as a double and the rest (the exact value is hi + lo), at the
 * arguments and at the arguments rounded to float (for the float functions); tests/test_c_runtime.py recomputes them.  The strict build's atan2, asin, acos and atan are within 2 ulp, its sin
 * and cos within 1 ulp; the float functions within 2 float ulps in both builds; the fast build's double functions
 * and its float sin and cos within its error budget, FAST_BUDGET radians (frontwheel.fast.ERROR_BUDGET).  Special
 * values (an argument zero or infinite) give the exact value, its sign too.
 */
#include <stdio.h>

#include "frontwheel_runtime.h"

#define FAST_BUDGET 1e-6

static int checks, failures;

static void check(int ok, const char *what, double a, double b, double got, double want)
{
    ++checks;
    if (!ok) {
        ++failures;
        printf("FAIL %s (%a, %a): %a, expected %a\n", what, a, b, got, want);
    }
}

/* x through memory the compiler cannot see into: no constant folding hides a flag or a result. */
static double opaque(double x)
{
    volatile double v = x;
    return v;
}

static int same_bits(double a, double b) { return fw_to_bits(a) == fw_to_bits(b); }

/* |got - (hi + lo)| in units in the last place of hi in the type (is_float: float's), at its exponent (at least
 * the type's smallest normal one). */
static double ulps(double got, double hi, double lo, int is_float)
{
    const int bits = is_float ? 24 : 53, emin = is_float ? -126 : -1022;
    int e;
    frexp(hi, &e);
    return fabs((got - hi) - lo) / ldexp(1.0, (e - 1 > emin ? e - 1 : emin) - bits + 1);
}

struct known {
    const char *f;  /* atan2 (of a, b), atan, asin, acos, sin, cos (of a) */
    double a, b;
    double at[2][2]; /* the exact value, hi and lo, at (a, b) and at (a, b) rounded to float */
};

static const struct known KNOWN[] = {
    {"atan2", 1.0, 1.0, {{0x1.921fb54442d18p-1, 0x1.1a62633145c07p-55}, {0x1.921fb54442d18p-1, 0x1.1a62633145c07p-55}}},
    {"atan2", 1.0, -1.0, {{0x1.2d97c7f3321d2p+1, 0x1.a79394c9e8a0ap-54}, {0x1.2d97c7f3321d2p+1, 0x1.a79394c9e8a0ap-54}}},
    {"atan2", -1.0, -1.0, {{-0x1.2d97c7f3321d2p+1, -0x1.a79394c9e8a0ap-54}, {-0x1.2d97c7f3321d2p+1, -0x1.a79394c9e8a0ap-54}}},
    {"atan2", 0.5, 1.0, {{0x1.dac670561bb4fp-2, 0x1.a2b7f222f65e2p-56}, {0x1.dac670561bb4fp-2, 0x1.a2b7f222f65e2p-56}}},
    {"atan2", 0.5000000000000001, 1.0, {{0x1.dac670561bb51p-2, 0x1.23cb112b988dep-61}, {0x1.dac670561bb4fp-2, 0x1.a2b7f222f65e2p-56}}},
    {"atan2", 0.49999999999999994, 1.0, {{0x1.dac670561bb4fp-2, -0x1.907b41103cd52p-56}, {0x1.dac670561bb4fp-2, 0x1.a2b7f222f65e2p-56}}},
    {"atan2", 1.0, 3.0, {{0x1.4978fa3269ee1p-2, 0x1.2419a87f2a458p-57}, {0x1.4978fa3269ee1p-2, 0x1.2419a87f2a458p-57}}},
    {"atan2", 3.0, 1.0, {{0x1.3fc176b7a8560p+0, -0x1.441a3bd3f1083p-59}, {0x1.3fc176b7a8560p+0, -0x1.441a3bd3f1083p-59}}},
    {"atan2", -2.0, 7.0, {{-0x1.1cfa95f7a8dcep-2, -0x1.55992f4f1456fp-56}, {-0x1.1cfa95f7a8dcep-2, -0x1.55992f4f1456fp-56}}},
    {"atan2", 0.3, -0.4, {{0x1.3fc176b7a8560p+1, 0x1.7116521f1b789p-55}, {0x1.3fc1769e0ebc7p+1, 0x1.ed4efc0702b98p-57}}},
    {"atan2", -0.6, 0.8, {{-0x1.4978fa3269ee1p-1, 0x1.078cc55a0476ep-55}, {-0x1.4978fa98d0545p-1, 0x1.1ca323ca9aca6p-59}}},
    {"atan2", 1e-10, 1.0, {{0x1.b7cdfd9d7bdbbp-34, -0x1.b0b0ffe8fae2bp-102}, {0x1.b7cdfe0000000p-34, -0x1.b0b1010bbf9b5p-102}}},
    {"atan2", 123.0, -0.0045, {{0x1.92221b1135f69p+0, -0x1.f27f5d035f1aap-54}, {0x1.92221b11343b4p+0, -0x1.2c9a0349a4458p-54}}},
    {"atan2", 1e+300, 1e-300, {{0x1.921fb54442d18p+0, 0x1.1a62633145c07p-54}, {0x1.921fb60000000p+0, 0.0}}},
    {"atan2", 1.5e-323, 3.5e-323, {{0x1.9e9bf3d20dc71p-2, -0x1.56e334a73e354p-57}, {0.0, 0.0}}},
    {"atan2", -3.5e-323, 1e-323, {{-0x1.4ae10fc6589a5p+0, 0x1.3b03e8a27f555p-54}, {-0.0, 0.0}}},
    {"atan2", 1.6853373139334212e+307, 2.247116418577895e+307, {{0x1.4978fa3269ee1p-1, 0x1.2419a87f2a458p-56}, {0x1.921fb60000000p-1, 0.0}}},
    {"atan2", 1.7976931348623157e+308, 1e+308, {{0x1.102acf2a42f9fp+0, 0x1.8f214283f8194p-57}, {0x1.921fb60000000p-1, 0.0}}},
    {"atan2", 1.1235582092889474e+307, 1.1235582092889473e+307, {{0x1.921fb54442d19p-1, -0x1.cb3b399d747f1p-56}, {0x1.921fb60000000p-1, 0.0}}},
    {"atan2", 4.203895392974451e-45, 9.80908925027372e-45, {{0x1.9e9bf3d20dc71p-2, -0x1.56e334a73e354p-57}, {0x1.9e9bf3d20dc71p-2, -0x1.56e334a73e354p-57}}},
    {"atan2", -9.80908925027372e-45, 2.802596928649634e-45, {{-0x1.4ae10fc6589a5p+0, 0x1.3b03e8a27f555p-54}, {-0x1.4ae10fc6589a5p+0, 0x1.3b03e8a27f555p-54}}},
    {"atan2", 3.190147189883798e+37, 4.253529586511731e+37, {{0x1.4978fa3269ee1p-1, 0x1.2419a87f2a458p-56}, {0x1.4978fa3269ee1p-1, 0x1.2419a87f2a458p-56}}},
    {"atan2", 3.4028234663852886e+38, 1e+38, {{0x1.48f3c30cf82ccp+0, -0x1.2f538d5035721p-54}, {0x1.48f3c3321d76ap+0, 0x1.f577583080016p-54}}},
    {"atan2", 1e+30, 1e-30, {{0x1.921fb54442d18p+0, 0x1.1a62633145c07p-54}, {0x1.921fb54442d18p+0, 0x1.1a62633145c07p-54}}},
    {"atan2", 0.5000001192092896, 1.0, {{0x1.dac676bc82164p-2, -0x1.c70d1a195143bp-58}, {0x1.dac676bc82164p-2, -0x1.c70d1a195143bp-58}}},
    {"atan2", 0.0, -0.0, {{0x1.921fb54442d18p+1, 0.0}, {0x1.921fb60000000p+1, 0.0}}},
    {"atan2", -0.0, -0.0, {{-0x1.921fb54442d18p+1, 0.0}, {-0x1.921fb60000000p+1, 0.0}}},
    {"atan2", 0.0, 0.0, {{0.0, 0.0}, {0.0, 0.0}}},
    {"atan2", -0.0, 1.0, {{-0.0, 0.0}, {-0.0, 0.0}}},
    {"atan2", 1.0, 0.0, {{0x1.921fb54442d18p+0, 0.0}, {0x1.921fb60000000p+0, 0.0}}},
    {"atan2", INFINITY, INFINITY, {{0x1.921fb54442d18p-1, 0.0}, {0x1.921fb60000000p-1, 0.0}}},
    {"atan2", INFINITY, -INFINITY, {{0x1.2d97c7f3321d2p+1, 0.0}, {0x1.2d97c80000000p+1, 0.0}}},
    {"atan2", -1.0, -INFINITY, {{-0x1.921fb54442d18p+1, 0.0}, {-0x1.921fb60000000p+1, 0.0}}},
    {"atan2", 1.0, INFINITY, {{0.0, 0.0}, {0.0, 0.0}}},
    {"atan2", -INFINITY, 2.0, {{-0x1.921fb54442d18p+0, 0.0}, {-0x1.921fb60000000p+0, 0.0}}},
    {"atan", 0.1, 0.0, {{0x1.983e282e2cc4dp-4, -0x1.7efe2835189c4p-58}, {0x1.983e28938f9ecp-4, -0x1.a422fd5a1db0bp-60}}},
    {"atan", -0.7, 0.0, {{-0x1.38b112d7bd4adp-1, -0x1.9d8e548ac1608p-56}, {-0x1.38b1129303bc3p-1, -0x1.9c07ae5260712p-55}}},
    {"atan", 1.0, 0.0, {{0x1.921fb54442d18p-1, 0x1.1a62633145c07p-55}, {0x1.921fb54442d18p-1, 0x1.1a62633145c07p-55}}},
    {"atan", 10.0, 0.0, {{0x1.789bd2c160054p+0, -0x1.f45503ccad255p-54}, {0x1.789bd2c160054p+0, -0x1.f45503ccad255p-54}}},
    {"atan", -10000000000.0, 0.0, {{-0x1.921fb543d4de0p+0, -0x1.408aa5768deb7p-54}, {-0x1.921fb543d4de0p+0, -0x1.408aa5768deb7p-54}}},
    {"atan", 3e-08, 0.0, {{0x1.01b2b29a4692ap-25, -0x1.70aebb37681dep-79}, {0x1.01b2b1fffffffp-25, -0x1.70aeb1722442ap-79}}},
    {"atan", -0.0, 0.0, {{-0.0, 0.0}, {-0.0, 0.0}}},
    {"atan", INFINITY, 0.0, {{0x1.921fb54442d18p+0, 0.0}, {0x1.921fb60000000p+0, 0.0}}},
    {"asin", 0.1, 0.0, {{0x1.9a49276037884p-4, 0x1.3925d6f4efa80p-59}, {0x1.9a4927c721fedp-4, 0x1.d06f9aba30f2cp-58}}},
    {"asin", -0.3, 0.0, {{-0x1.380159e14f6ffp-2, 0x1.faba2e0185aa0p-56}, {-0x1.38015ab7ffc0ep-2, 0x1.3faa7a7a211ffp-56}}},
    {"asin", 0.5, 0.0, {{0x1.0c152382d7366p-1, -0x1.ee6913347c2a6p-55}, {0x1.0c152382d7366p-1, -0x1.ee6913347c2a6p-55}}},
    {"asin", 0.5000000000000001, 0.0, {{0x1.0c152382d7367p-1, -0x1.4fff41d06f634p-55}, {0x1.0c152382d7366p-1, -0x1.ee6913347c2a6p-55}}},
    {"asin", -0.5000000000000001, 0.0, {{-0x1.0c152382d7367p-1, 0x1.4fff41d06f634p-55}, {-0x1.0c152382d7366p-1, 0x1.ee6913347c2a6p-55}}},
    {"asin", 0.5000000596046448, 0.0, {{0x1.0c1525d20c1fdp-1, -0x1.4339acd2dba1bp-58}, {0x1.0c1525d20c1fdp-1, -0x1.4339acd2dba1bp-58}}},
    {"asin", 0.6, 0.0, {{0x1.4978fa3269ee1p-1, -0x1.b7ccaf01ab750p-57}, {0x1.4978fb3269ee4p-1, 0x1.2419b6d47fa39p-56}}},
    {"asin", 0.69157, 0.0, {{0x1.86fe7e54137cfp-1, 0x1.30001f379dbc0p-56}, {0x1.86fe7d9550546p-1, -0x1.51abc4e1d5e41p-55}}},
    {"asin", 0.7, 0.0, {{0x1.8d00e692afd95p-1, 0x1.3922d1ae3b05ep-55}, {0x1.8d00e6034c58ep-1, -0x1.d7774bcc37269p-58}}},
    {"asin", -0.9, 0.0, {{-0x1.1ea93705fa172p+0, -0x1.797aca4b76b6ep-55}, {-0x1.1ea9361b0e22bp+0, -0x1.4c0b2f53c508dp-54}}},
    {"asin", 0.999999, 0.0, {{0x1.91c306b2c13adp+0, -0x1.fb5513da6b051p-54}, {0x1.91c269af87d7ep+0, 0x1.f0e847356d457p-56}}},
    {"asin", 0.9999999999999999, 0.0, {{0x1.921fb50442d18p+0, 0x1.1a6263269b15cp-54}, {0x1.921fb54442d18p+0, 0x1.1a62633145c07p-54}}},
    {"asin", 1.0, 0.0, {{0x1.921fb54442d18p+0, 0x1.1a62633145c07p-54}, {0x1.921fb54442d18p+0, 0x1.1a62633145c07p-54}}},
    {"asin", -1.0, 0.0, {{-0x1.921fb54442d18p+0, -0x1.1a62633145c07p-54}, {-0x1.921fb54442d18p+0, -0x1.1a62633145c07p-54}}},
    {"asin", 1e-05, 0.0, {{0x1.4f8b588e4e940p-17, -0x1.75b1ba32ae372p-71}, {0x1.4f8b58001804fp-17, -0x1.7d544a1eb7827p-71}}},
    {"asin", -1e-200, 0.0, {{-0x1.87e92154ef7acp-665, 0.0}, {-0.0, 0.0}}},
    {"asin", 0.0, 0.0, {{0.0, 0.0}, {0.0, 0.0}}},
    {"asin", -0.0, 0.0, {{-0.0, 0.0}, {-0.0, 0.0}}},
    {"acos", 0.1, 0.0, {{0x1.787b22ce3f590p+0, 0x1.09934799e432ep-58}, {0x1.787b22c7d0b19p+0, 0x1.bd5b6985a2b14p-54}}},
    {"acos", -0.3, 0.0, {{0x1.e0200bbc96ad8p+0, -0x1.9130a13c6ea84p-56}, {0x1.e0200bf242c1cp+0, -0x1.35883b6d42879p-54}}},
    {"acos", 0.5, 0.0, {{0x1.0c152382d7366p+0, -0x1.ee6913347c2a6p-54}, {0x1.0c152382d7366p+0, -0x1.ee6913347c2a6p-54}}},
    {"acos", 0.5000000000000001, 0.0, {{0x1.0c152382d7365p+0, -0x1.ecefdf34146f9p-57}, {0x1.0c152382d7366p+0, -0x1.ee6913347c2a6p-54}}},
    {"acos", -0.5000000000000001, 0.0, {{0x1.0c152382d7366p+1, -0x1.8d9d3db6f1f13p-54}, {0x1.0c152382d7366p+1, -0x1.ee6913347c2a6p-53}}},
    {"acos", 0.5000000596046448, 0.0, {{0x1.0c15225b3cc1ap+0, -0x1.a2d40403190afp-55}, {0x1.0c15225b3cc1ap+0, -0x1.a2d40403190afp-55}}},
    {"acos", 0.6, 0.0, {{0x1.dac670561bb50p-1, -0x1.5d480ddd09a1ep-55}, {0x1.dac66f561bb4cp-1, 0x1.a2b7eaf84baf1p-55}}},
    {"acos", 0.69157, 0.0, {{0x1.9d40ec3472261p-1, 0x1.9cc4b6c6bca2ep-55}, {0x1.9d40ecf3354ebp-1, -0x1.e63dd2ee7a6c6p-57}}},
    {"acos", 0.7, 0.0, {{0x1.973e83f5d5c9bp-1, 0x1.f743e968a0f60p-56}, {0x1.973e8485394a3p-1, -0x1.904c5023ed9a5p-55}}},
    {"acos", -0.9, 0.0, {{0x1.586476251e745p+1, 0x1.d71fc857011bep-54}, {0x1.586475afa87a2p+1, -0x1.99926d7af536cp-54}}},
    {"acos", 0.999999, 0.0, {{0x1.72ba46065af16p-10, -0x1.2223d13cea1f2p-64}, {0x1.752e52ebe689ep-10, 0x1.428b1f53789edp-65}}},
    {"acos", 0.9999999999999999, 0.0, {{0x1.0000000000000p-26, 0x1.5555555555555p-83}, {0.0, 0.0}}},
    {"acos", 1.0, 0.0, {{0.0, 0.0}, {0.0, 0.0}}},
    {"acos", -1.0, 0.0, {{0x1.921fb54442d18p+1, 0x1.1a62633145c07p-53}, {0x1.921fb54442d18p+1, 0x1.1a62633145c07p-53}}},
    {"acos", 1e-05, 0.0, {{0x1.921f0d7e968a6p+0, -0x1.7039c3ebba4c7p-55}, {0x1.921f0d7e96d18p+0, -0x1.e63ade2495303p-54}}},
    {"acos", -1e-200, 0.0, {{0x1.921fb54442d18p+0, 0x1.1a62633145c07p-54}, {0x1.921fb60000000p+0, 0.0}}},
    {"acos", 0.0, 0.0, {{0x1.921fb54442d18p+0, 0.0}, {0x1.921fb60000000p+0, 0.0}}},
    {"acos", -0.0, 0.0, {{0x1.921fb54442d18p+0, 0.0}, {0x1.921fb60000000p+0, 0.0}}},
    {"acos", -0.5, 0.0, {{0x1.0c152382d7366p+1, -0x1.ee6913347c2a6p-53}, {0x1.0c152382d7366p+1, -0x1.ee6913347c2a6p-53}}},
    {"acos", -0.999999, 0.0, {{0x1.91f15dfb82062p+1, 0x1.8f86a7ab6d5dbp-53}, {0x1.91f10f79e554bp+1, 0x1.969c74fea111dp-54}}},
    {"sin", 0.0, 0.0, {{0.0, 0.0}, {0.0, 0.0}}},
    {"cos", 0.0, 0.0, {{0x1.0000000000000p+0, 0.0}, {0x1.0000000000000p+0, 0.0}}},
    {"sin", -0.0, 0.0, {{0.0, 0.0}, {0.0, 0.0}}},
    {"cos", -0.0, 0.0, {{0x1.0000000000000p+0, 0.0}, {0x1.0000000000000p+0, 0.0}}},
    {"sin", 1e-08, 0.0, {{0x1.5798ee2308c3ap-27, -0x1.9ca58cce0be35p-83}, {0x1.5798ee0000000p-27, -0x1.9ca58c4fd2828p-83}}},
    {"cos", 1e-08, 0.0, {{0x1.0000000000000p+0, -0x1.cd2b297d889bcp-55}, {0x1.0000000000000p+0, -0x1.cd2b291f7d440p-55}}},
    {"sin", 0.1, 0.0, {{0x1.98eaecb8bcb2cp-4, 0x1.c687ae84515ddp-59}, {0x1.98eaed1ea022bp-4, -0x1.cf97c3cb40d73p-58}}},
    {"cos", 0.1, 0.0, {{0x1.fd712f9a817c1p-1, -0x1.fb7ab33ee2672p-55}, {0x1.fd712f993a59bp-1, 0x1.0395697e81ac3p-57}}},
    {"sin", -0.5, 0.0, {{-0x1.eaee8744b05f0p-2, 0x1.789b43c9b027dp-58}, {-0x1.eaee8744b05f0p-2, 0x1.789b43c9b027dp-58}}},
    {"cos", -0.5, 0.0, {{0x1.c1528065b7d50p-1, -0x1.892111312e828p-55}, {0x1.c1528065b7d50p-1, -0x1.892111312e828p-55}}},
    {"sin", 0.78, 0.0, {{0x1.68143d72d4ce4p-1, 0x1.eebd481200604p-55}, {0x1.68143cc41dfe2p-1, -0x1.5ed7f980b6622p-58}}},
    {"cos", 0.78, 0.0, {{0x1.6bfcdbf817bfap-1, 0x1.5242555683f8bp-55}, {0x1.6bfcdca4ee436p-1, 0x1.a07330cdb793dp-56}}},
    {"sin", -0.78, 0.0, {{-0x1.68143d72d4ce4p-1, -0x1.eebd481200604p-55}, {-0x1.68143cc41dfe2p-1, 0x1.5ed7f980b6622p-58}}},
    {"cos", -0.78, 0.0, {{0x1.6bfcdbf817bfap-1, 0x1.5242555683f8bp-55}, {0x1.6bfcdca4ee436p-1, 0x1.a07330cdb793dp-56}}},
    {"sin", 1.0, 0.0, {{0x1.aed548f090ceep-1, 0x1.06374f484e288p-59}, {0x1.aed548f090ceep-1, 0x1.06374f484e288p-59}}},
    {"cos", 1.0, 0.0, {{0x1.14a280fb5068cp-1, -0x1.b71edcc9344bcp-55}, {0x1.14a280fb5068cp-1, -0x1.b71edcc9344bcp-55}}},
    {"sin", -2.0, 0.0, {{-0x1.d18f6ead1b446p-1, 0x1.02a3dbf3bffb2p-56}, {-0x1.d18f6ead1b446p-1, 0x1.02a3dbf3bffb2p-56}}},
    {"cos", -2.0, 0.0, {{-0x1.aa22657537205p-2, 0x1.6f3341d4d1235p-56}, {-0x1.aa22657537205p-2, 0x1.6f3341d4d1235p-56}}},
    {"sin", 2.35, 0.0, {{0x1.6c463c3c6c9e8p-1, 0x1.95d1471066c3ep-56}, {0x1.6c463e7c1639cp-1, 0x1.0b6ea83fe5fb3p-55}}},
    {"cos", 2.35, 0.0, {{-0x1.67ca02266d8b1p-1, 0x1.a99d0638a47a2p-55}, {-0x1.67c9ffdf96c27p-1, 0x1.aed7f84e09e47p-56}}},
    {"sin", -2.35, 0.0, {{-0x1.6c463c3c6c9e8p-1, -0x1.95d1471066c3ep-56}, {-0x1.6c463e7c1639cp-1, -0x1.0b6ea83fe5fb3p-55}}},
    {"cos", -2.35, 0.0, {{-0x1.67ca02266d8b1p-1, 0x1.a99d0638a47a2p-55}, {-0x1.67c9ffdf96c27p-1, 0x1.aed7f84e09e47p-56}}},
    {"sin", 3.14159, 0.0, {{0x1.6428a6aa44cd0p-19, 0x1.2adb045dcbd41p-73}, {0x1.54442d184507dp-19, 0x1.7b74c447e25bdp-73}}},
    {"cos", 3.14159, 0.0, {{-0x1.fffffffff8420p-1, 0x1.15fe14d00bfbbp-55}, {-0x1.fffffffff8eefp-1, 0x1.29f077520b49fp-55}}},
    {"sin", 10.0, 0.0, {{-0x1.1689ef5f34f52p-1, -0x1.673fd915f0127p-55}, {-0x1.1689ef5f34f52p-1, -0x1.673fd915f0127p-55}}},
    {"cos", 10.0, 0.0, {{-0x1.ad9ac890c6b1fp-1, -0x1.04f7e2a0b9995p-56}, {-0x1.ad9ac890c6b1fp-1, -0x1.04f7e2a0b9995p-56}}},
    {"sin", -100.0, 0.0, {{0x1.03425b78c4db8p-1, 0x1.c23d8557420fbp-59}, {0x1.03425b78c4db8p-1, 0x1.c23d8557420fbp-59}}},
    {"cos", -100.0, 0.0, {{0x1.b981dbf665fdfp-1, 0x1.8fd0cdcd985e8p-55}, {0x1.b981dbf665fdfp-1, 0x1.8fd0cdcd985e8p-55}}},
    {"sin", 12345.678, 0.0, {{-0x1.687d5890974a5p-1, -0x1.6a6c3056ad519p-56}, {-0x1.689610f38680cp-1, -0x1.60adaeeba2ac9p-55}}},
    {"cos", 12345.678, 0.0, {{0x1.6b94c3bbe24b8p-1, -0x1.c9c50dc8917f6p-56}, {0x1.6b7c3f7d685d6p-1, -0x1.ad837f91e4d1cp-58}}},
    {"sin", 99999.0, 0.0, {{0x1.b8727670dd450p-1, 0x1.f81c0b719c92ap-56}, {0x1.b8727670dd450p-1, 0x1.f81c0b719c92ap-56}}},
    {"cos", 99999.0, 0.0, {{-0x1.050e628324337p-1, 0x1.eaebff4e41d98p-55}, {-0x1.050e628324337p-1, 0x1.eaebff4e41d98p-55}}},
    {"sin", -100000.0, 0.0, {{-0x1.24daa9c527e96p-5, -0x1.c767d8e3e1ca8p-60}, {-0x1.24daa9c527e96p-5, -0x1.c767d8e3e1ca8p-60}}},
    {"cos", -100000.0, 0.0, {{-0x1.ffac3841b3da7p-1, -0x1.b085bf2c1a978p-56}, {-0x1.ffac3841b3da7p-1, -0x1.b085bf2c1a978p-56}}},
    {"sin", 100001.0, 0.0, {{-0x1.a4ab1c2190342p-1, -0x1.a063d5faea01cp-56}, {-0x1.a4ab1c2190342p-1, -0x1.a063d5faea01cp-56}}},
    {"cos", 100001.0, 0.0, {{-0x1.23dc16ebb5fb1p-1, -0x1.ddcd8990118dfp-60}, {-0x1.23dc16ebb5fb1p-1, -0x1.ddcd8990118dfp-60}}},
    {"sin", 1000000.0, 0.0, {{-0x1.6664b2568d867p-2, -0x1.264732d26e9b9p-56}, {-0x1.6664b2568d867p-2, -0x1.264732d26e9b9p-56}}},
    {"cos", 1000000.0, 0.0, {{0x1.df9df9906d32cp-1, 0x1.abb226a0c6680p-55}, {0x1.df9df9906d32cp-1, 0x1.abb226a0c6680p-55}}},
    {"sin", 1e+22, 0.0, {{-0x1.b453ab76bf397p-1, -0x1.f453790772648p-58}, {-0x1.77d988f563719p-1, 0x1.f0d91da7601a8p-57}}},
    {"cos", 1e+22, 0.0, {{0x1.0be2cef01c8f4p-1, -0x1.b2d1bc8018c4fp-55}, {0x1.5baded759a40dp-1, -0x1.59f5fd856990fp-55}}},
    {"sin", -1e+300, 0.0, {{0x1.a2c16b010e385p-1, 0x1.b900a1f54ecd2p-55}, {NAN, NAN}}},
    {"cos", -1e+300, 0.0, {{-0x1.2699022adc4c1p-1, 0x1.edd5594b5c574p-56}, {NAN, NAN}}},
};

enum form { FULL, LEAN, OUTSIDE };

/* Function f of the type (sfx: none or f) in a form: the full one, the lean one, or 1 if outside the lean one. */
#define FORMS(sfx, name, ...) \
    (form == FULL ? (double)fw_##name##sfx(__VA_ARGS__) \
     : form == LEAN ? (double)fw_##name##sfx##_lean(__VA_ARGS__) : (double)(fw_##name##sfx##_outside(__VA_ARGS__) != 0))
#define EVAL(sfx, T) \
    if (!strcmp(f, "atan2")) return FORMS(sfx, atan2, (T)a, (T)b); \
    if (!strcmp(f, "atan")) return FORMS(sfx, atan, (T)a); \
    if (!strcmp(f, "asin")) return FORMS(sfx, asin, (T)a); \
    if (!strcmp(f, "acos")) return FORMS(sfx, acos, (T)a);

static double eval(const char *f, int is_float, enum form form, double a, double b)
{
    if (is_float) {
        EVAL(f, float)
    } else {
        EVAL(, double)
    }
    return NAN;
}

/* Each inverse function over n values in a loop that vectorises, in the target clones where the build has them. */
#define LOOP(name, T, ...) \
    static FW_CLONES void loop_##name(size_t n, const double *restrict a, const double *restrict b, double *restrict out) \
    { \
        (void)b; \
        for (size_t i = 0; i < n; ++i) \
            out[i] = (double)fw_##name(__VA_ARGS__); \
    }
LOOP(atan2, double, a[i], b[i])
LOOP(atan2f, float, (float)a[i], (float)b[i])
LOOP(asin, double, a[i])
LOOP(asinf, float, (float)a[i])
LOOP(acos, double, a[i])
LOOP(acosf, float, (float)a[i])
LOOP(atan, double, a[i])
LOOP(atanf, float, (float)a[i])

typedef void (*loop_fn)(size_t, const double *restrict, const double *restrict, double *restrict);

static loop_fn loop_of(const char *f, int is_float)
{
    if (!strcmp(f, "atan2"))
        return is_float ? loop_atan2f : loop_atan2;
    if (!strcmp(f, "asin"))
        return is_float ? loop_asinf : loop_asin;
    if (!strcmp(f, "acos"))
        return is_float ? loop_acosf : loop_acos;
    return is_float ? loop_atanf : loop_atan;
}

static int special(double x) { return x == 0 || isinf(x); }

/* The known values of the inverse functions: the full form within its bound (exact at special values), the lean
 * form with the full form's bits wherever the value is not outside it, and the vectorised loop (its clones) with
 * the scalar call's bits in the strict build (the fast build contracts to FMA differently: within the bound). */
static void test_inverse_functions(void)
{
    enum { N = sizeof KNOWN / sizeof KNOWN[0] };
    static double a[N], b[N], full[N], loop[N];
    for (const char *const *f = (const char *const[]){"atan2", "atan", "asin", "acos", NULL}; *f; ++f)
        for (int is_float = 0; is_float < 2; ++is_float) {
            size_t n = 0;
            for (size_t k = 0; k < N; ++k) {
                const struct known *r = &KNOWN[k];
                if (strcmp(r->f, *f))
                    continue;
                /* the arguments in the type (float: a value past its range is infinite, as the conversion makes it) */
                const double ra = is_float ? (double)(float)r->a : r->a, rb = is_float ? (double)(float)r->b : r->b;
                const double hi = r->at[is_float][0], lo = r->at[is_float][1];
                const double got = eval(*f, is_float, FULL, opaque(ra), opaque(rb));
                int ok;
                if (special(ra) || (!strcmp(*f, "atan2") && special(rb)))
                    ok = same_bits(got, hi);
#ifdef FW_FAST
                else if (!is_float)
                    ok = fabs((got - hi) - lo) <= FAST_BUDGET;
#endif
                else
                    ok = ulps(got, hi, lo, is_float) <= 2.0;
                check(ok, is_float ? "float" : *f, ra, rb, got, hi);
                if (eval(*f, is_float, OUTSIDE, ra, rb) == 0.0)
                    check(same_bits(eval(*f, is_float, LEAN, ra, rb), got), "lean form", ra, rb, eval(*f, is_float, LEAN, ra, rb), got);
                a[n] = ra, b[n] = rb, full[n++] = got;
            }
            check(n >= 8, "enough known values", (double)n, 0, 0, 0);
            loop_of(*f, is_float)(n, a, b, loop);
            for (size_t k = 0; k < n; ++k)
#ifdef FW_FAST
                check(fabs(loop[k] - full[k]) <= (is_float ? 4e-7 : FAST_BUDGET) * fmax(1.0, fabs(full[k])) ||
                      same_bits(loop[k], full[k]), "vectorised loop", a[k], b[k], loop[k], full[k]);
#else
                check(same_bits(loop[k], full[k]), "vectorised loop", a[k], b[k], loop[k], full[k]);
#endif
        }
}

/* Which values are outside the lean forms: atan2's larger magnitude 0 or beyond the scaling (2^1020, in float
 * 2^124), NaN too; asin's and acos's |x| above 1/2. */
static void test_outside(void)
{
    const double d_big = ldexp(1.0, 1020), f_big = ldexp(1.0, 124);
    const double cases[][4] = { /* (is_float, a, b, outside) */
        {0, 1.0, 2.0, 0}, {0, 0.0, 0.0, 1}, {0, 0.0, 1e-300, 0}, {0, d_big, 1.0, 0}, {0, nextafter(d_big, INFINITY), 1.0, 1},
        {0, 1.0, -INFINITY, 1}, {0, NAN, 1.0, 1}, {1, f_big, 1.0, 0}, {1, ldexp(1.0, 125), 1.0, 1}, {1, 0.0, -0.0, 1},
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; ++k) {
        const double *c = cases[k];
        const double got = eval("atan2", (int)c[0], OUTSIDE, c[1], c[2]);
        check(got == c[3], "atan2 outside", c[1], c[2], got, c[3]);
    }
    const double unit[][2] = {{0.5, 0}, {-0.5, 0}, {nextafter(0.5, 1.0), 1}, {-0.75, 1}, {NAN, 1}, {0.0, 0}};
    for (int is_float = 0; is_float < 2; ++is_float)
        for (size_t k = 0; k < sizeof unit / sizeof unit[0]; ++k)
            for (const char *const *f = (const char *const[]){"asin", "acos", NULL}; *f; ++f) {
                const double x = is_float && unit[k][0] == nextafter(0.5, 1.0) ? (double)nextafterf(0.5f, 1.0f) : unit[k][0];
                const double got = eval(*f, is_float, OUTSIDE, x, 0);
                check(got == unit[k][1], "asin/acos outside", x, is_float, got, unit[k][1]);
            }
}

/* NaN in, NaN out with no invalid, divide or overflow flag; asin and acos past +-1 NaN with the invalid flag. */
static void test_nan_and_flags(void)
{
    const int bad = FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW;
    for (int is_float = 0; is_float < 2; ++is_float)
        for (const char *const *f = (const char *const[]){"atan2", "atan", "asin", "acos", NULL}; *f; ++f) {
            const double args[][2] = {{NAN, 1.0}, {1.0, NAN}, {NAN, NAN}, {-NAN, INFINITY}};
            for (size_t k = 0; k < sizeof args / sizeof args[0]; ++k)
                for (int form = FULL; form <= LEAN; ++form) {
                    if (strcmp(*f, "atan2") && !isnan(args[k][0]))
                        continue; /* (the others have one argument) */
                    feclearexcept(FE_ALL_EXCEPT);
                    const double got = eval(*f, is_float, (enum form)form, opaque(args[k][0]), opaque(args[k][1]));
                    const int flags = fetestexcept(bad);
                    check(isnan(got), "NaN in, NaN out", args[k][0], args[k][1], got, NAN);
#ifndef FW_FAST
                    check(flags == 0, "no flag for a NaN", args[k][0], args[k][1], (double)flags, 0);
#else
                    (void)flags; /* (-fno-trapping-math: the flags are not the fast build's promise) */
#endif
                }
            if (!strcmp(*f, "asin") || !strcmp(*f, "acos")) {
                feclearexcept(FE_ALL_EXCEPT);
                const double got = eval(*f, is_float, FULL, opaque(1.5), 0);
                check(isnan(got), "past 1, NaN", 1.5, 0, got, NAN);
#ifndef FW_FAST
                check(fetestexcept(FE_INVALID) != 0, "past 1, invalid", 1.5, 0, 0, 1);
#endif
            }
        }
}

/* sin and cos: FW_SINCOS_DOUBLE inline, fw_sincos_block (any size: the reduction, libm beyond FW_REDUCTION_LIMIT),
 * fw_sincos_small_block with the block's bits within FW_NO_REDUCTION, and the inline forms of the kernels' algebra,
 * FW_SINCOS_SMALL and FW_SINCOS_WIDE (the fast build's in float, with fw_sincos_wide_block their bits). */
static void test_sincos(void)
{
    enum { N = sizeof KNOWN / sizeof KNOWN[0] };
    static double x[N], s[N], c[N], ss[N], cs[N], want_s[N][2][2], want_c[N][2][2]; /* (as KNOWN's at) */
    size_t n = 0;
    for (size_t k = 0; k < N; ++k)
        if (!strcmp(KNOWN[k].f, "sin")) {
            x[n] = KNOWN[k].a;
            memcpy(want_s[n], KNOWN[k].at, sizeof want_s[n]);
            for (size_t q = 0; q < N; ++q)
                if (!strcmp(KNOWN[q].f, "cos") && same_bits(KNOWN[q].a, x[n]))
                    memcpy(want_c[n], KNOWN[q].at, sizeof want_c[n]);
            ++n;
        }
    check(n >= 16, "enough sin and cos values", (double)n, 0, 0, 0);
    fw_sincos_block(n, x, s, c);
    for (size_t j = 0; j < n; ++j) {
        check(ulps(s[j], want_s[j][0][0], want_s[j][0][1], 0) <= 1.0, "fw_sincos_block sin", x[j], 0, s[j], want_s[j][0][0]);
        check(ulps(c[j], want_c[j][0][0], want_c[j][0][1], 0) <= 1.0, "fw_sincos_block cos", x[j], 0, c[j], want_c[j][0][0]);
        if (fabs(x[j]) > FW_NO_REDUCTION)
            continue;
        double si, ci;
        FW_SINCOS_DOUBLE(opaque(x[j]), si, ci);
#ifdef FW_FAST
        /* (the fast build contracts to FMA in the x86-64-v3 clone of fw_sincos_block, not here: the same to 1 ulp) */
        check(ulps(si, want_s[j][0][0], want_s[j][0][1], 0) <= 1.0 && ulps(ci, want_c[j][0][0], want_c[j][0][1], 0) <= 1.0,
              "FW_SINCOS_DOUBLE", x[j], 0, si, want_s[j][0][0]);
#else
        check(same_bits(si, s[j]) && same_bits(ci, c[j]), "FW_SINCOS_DOUBLE", x[j], 0, si, s[j]);
#endif
    }
    /* the block's angles within FW_NO_REDUCTION (the known ones come first), and one value repeated (computed once) */
    size_t m = 0;
    while (m < n && fabs(x[m]) <= FW_NO_REDUCTION)
        ++m;
    check(m >= 5, "small angles first", (double)m, 0, 0, 0);
    fw_sincos_small_block(m, x, ss, cs);
    for (size_t j = 0; j < m; ++j)
        check(same_bits(ss[j], s[j]) && same_bits(cs[j], c[j]), "fw_sincos_small_block", x[j], 0, ss[j], s[j]);
    double r[FW_BLOCK], rs[FW_BLOCK], rc[FW_BLOCK];
    for (size_t j = 0; j < FW_BLOCK; ++j)
        r[j] = x[n - 1];
    fw_sincos_block(FW_BLOCK, r, rs, rc);
    for (size_t j = 0; j < FW_BLOCK; ++j)
        check(same_bits(rs[j], s[n - 1]) && same_bits(rc[j], c[n - 1]), "a repeated value", r[j], 0, rs[j], s[n - 1]);
    /* NaN and the infinities: NaN */
    const double odd[3] = {NAN, INFINITY, -INFINITY};
    double os[3], oc[3];
    fw_sincos_block(3, odd, os, oc);
    for (int j = 0; j < 3; ++j)
        check(isnan(os[j]) && isnan(oc[j]), "sin, cos of NaN and infinity", odd[j], 0, os[j], NAN);
    /* the kernels' inline forms, and the fast build's block form of FW_SINCOS_WIDE */
    double ws[N], wc[N];
    size_t nw = 0;
    while (nw < n && fabs(x[nw]) <= FW_WIDE)
        ++nw;
    fw_sincos_wide_block(nw, x, ws, wc);
    for (size_t j = 0; j < nw; ++j) {
        FW_ALGEBRA_T si, ci, wi, wci;
        FW_SINCOS_WIDE(opaque(x[j]), wi, wci);
#ifdef FW_FAST
        /* (the block form is a clone, contracted to FMA on x86-64-v3: its own budget) */
        check(fabs(ws[j] - want_s[j][1][0]) <= FAST_BUDGET && fabs(wc[j] - want_c[j][1][0]) <= FAST_BUDGET, "fw_sincos_wide_block",
              x[j], 0, ws[j], want_s[j][1][0]);
        check(fabs(wi - want_s[j][1][0]) <= FAST_BUDGET && fabs(wci - want_c[j][1][0]) <= FAST_BUDGET, "FW_SINCOS_WIDE", x[j], 0, wi,
              want_s[j][1][0]);
        if (j < m) {
            FW_SINCOS_SMALL(opaque(x[j]), si, ci);
            check(fabs(si - want_s[j][1][0]) <= FAST_BUDGET && fabs(ci - want_c[j][1][0]) <= FAST_BUDGET, "FW_SINCOS_SMALL", x[j],
                  0, si, want_s[j][1][0]);
        }
#else
        (void)si, (void)ci;
        check(same_bits(ws[j], s[j]) && same_bits(wc[j], c[j]), "fw_sincos_wide_block", x[j], 0, ws[j], s[j]);
        check(same_bits(wi, s[j]) && same_bits(wci, c[j]), "FW_SINCOS_WIDE", x[j], 0, wi, s[j]);
#endif
    }
#ifdef FW_FAST
    check(nw > m, "wide angles", (double)nw, (double)m, 0, 0);
#else
    check(nw == m && FW_WIDE == FW_NO_REDUCTION, "the strict build's wide range", (double)nw, (double)m, 0, 0);
#endif
}

/* The helpers of the kernels' loops. */
static void test_helpers(void)
{
    const double units[][2] = {{1.0, 1.0}, {-1.0, -1.0}, {0.5, NAN}, {0.0, NAN}, {NAN, NAN}, {INFINITY, NAN}};
    for (size_t k = 0; k < sizeof units / sizeof units[0]; ++k) {
        const double got = fw_unit_or_nan(units[k][0]);
        check(isnan(units[k][1]) ? isnan(got) : same_bits(got, units[k][1]), "fw_unit_or_nan", units[k][0], 0, got, units[k][1]);
        check(fw_not_unit(units[k][0]) == isnan(units[k][1]), "fw_not_unit", units[k][0], 0, fw_not_unit(units[k][0]), 0);
    }
    const uint64_t lim = FW_NO_REDUCTION_BITS;
    check(same_bits(fw_from_bits(lim), FW_NO_REDUCTION), "FW_NO_REDUCTION_BITS", FW_NO_REDUCTION, 0, fw_from_bits(lim), 0);
    check(same_bits(fw_from_bits(FW_WIDE_BITS), FW_WIDE), "FW_WIDE_BITS", FW_WIDE, 0, fw_from_bits(FW_WIDE_BITS), 0);
    const double beyond[][2] = {{0.78, 0}, {-0.78, 0}, {nextafter(0.78, 1.0), 1}, {-1.0, 1}, {NAN, 1}, {-INFINITY, 1}};
    for (size_t k = 0; k < sizeof beyond / sizeof beyond[0]; ++k) {
        const double x = beyond[k][0];
        check(fw_beyond(x, lim) == (uint64_t)beyond[k][1], "fw_beyond", x, 0, (double)fw_beyond(x, lim), beyond[k][1]);
        check(fw_beyond_mask(x, lim) == (uint64_t)0 - (uint64_t)beyond[k][1], "fw_beyond_mask", x, 0, 0, 0);
        check(same_bits(fw_within(x, lim), beyond[k][1] ? 0.0 : x), "fw_within", x, 0, fw_within(x, lim), 0);
    }
    check(fw_above(fw_to_bits(2.0), fw_to_bits(1.0)) == ~(uint64_t)0 && fw_above(fw_to_bits(1.0), fw_to_bits(1.0)) == 0 &&
          fw_abovef(fw_to_bitsf(INFINITY), fw_to_bitsf(3e38f)) == ~(uint32_t)0 && fw_abovef(0u, 1u) == 0,
          "fw_above, fw_abovef", 0, 0, 0, 0);
    check(fw_select(~(uint64_t)0, 1.0, 2.0) == 1.0 && fw_select(0, 1.0, 2.0) == 2.0 && fw_selectf(~0u, 1.0f, 2.0f) == 1.0f &&
          fw_selectf(0u, 1.0f, 2.0f) == 2.0f, "fw_select, fw_selectf", 0, 0, 0, 0);
    check(fw_from_bitsf(fw_to_bitsf(-0.1f)) == -0.1f && fw_to_bitsf(1.0f) == 0x3f800000u && fw_to_bits(1.0) == 0x3ff0000000000000u,
          "fw_to_bits, fw_to_bitsf", 0, 0, 0, 0);
    /* rows: a broadcast input is alike in every row; one value off in any row (the last, or one inside) is not */
    double rows[3 * 5], g[3 * 5];
    for (int j = 0; j < 15; ++j)
        rows[j] = (double)(j % 3) - 0.25;
    check(fw_rows_alike(5, 3, rows) && fw_rows_alike(1, 3, rows) && fw_distinct(5, rows) == 5, "fw_rows_alike", 0, 0, 0, 0);
    check(fw_same_rows(5, 3, rows, g) && !memcmp(g, rows, sizeof g), "fw_same_rows", 0, 0, 0, 0);
    rows[7] = -0.0;
    check(!fw_rows_alike(5, 3, rows) && !fw_same_rows(5, 3, rows, g), "a row not alike", 7, 0, 0, 0);
    rows[7] = 0.75, rows[14] = 1.0;
    check(!fw_rows_alike(5, 3, rows), "the last row not alike", 14, 0, 0, 0);
    const double same[4] = {0.3, 0.3, 0.3, 0.3};
    double s4[4] = {1, 2, 3, 4}, c4[4] = {5, 6, 7, 8};
    check(fw_distinct(4, same) == 1, "fw_distinct", 0, 0, 0, 0);
    fw_copy_first(1, 4, s4, c4);
    check(s4[3] == 1 && c4[2] == 5, "fw_copy_first", 0, 0, s4[3], 1);
    fw_copy_first(4, 4, c4, s4);
    check(c4[1] == 5 && s4[1] == 1, "fw_copy_first of all", 0, 0, c4[1], 5);
    /* the algebra's type, its constants and functions, and a block's results (fw_out_t), in both builds */
#ifdef FW_FAST
    check(sizeof(FW_ALGEBRA_T) == sizeof(float) && sizeof(fw_out_t) == sizeof(float) && sizeof(fw_bits_t) == 4, "the fast types", 0, 0, 0, 0);
#else
    check(sizeof(FW_ALGEBRA_T) == sizeof(double) && sizeof(fw_out_t) == sizeof(double) && sizeof(fw_bits_t) == 8, "the strict types", 0, 0, 0, 0);
#endif
    check(sizeof(FW_L(1)) == sizeof(FW_ALGEBRA_T) && sizeof(fw_algebra_sqrt(FW_L(2))) == sizeof(FW_ALGEBRA_T) &&
          sizeof(fw_algebra_atan2(FW_L(1), FW_L(2))) == sizeof(FW_ALGEBRA_T) &&
          sizeof(fw_algebra_asin_outside(FW_L(0.5))) == sizeof(fw_algebra_bits_t), "the algebra's functions' types", 0, 0, 0, 0);
    const FW_ALGEBRA_T h = FW_L(0.25);
    check(same_bits((double)fw_algebra_atan2(h, FW_L(1)), eval("atan2", sizeof h == 4, FULL, 0.25, 1)) &&
          same_bits((double)fw_algebra_asin_lean(h), eval("asin", sizeof h == 4, LEAN, 0.25, 0)) &&
          same_bits((double)fw_algebra_acos(h), eval("acos", sizeof h == 4, FULL, 0.25, 0)) &&
          same_bits((double)fw_algebra_atan_lean(h), eval("atan", sizeof h == 4, LEAN, 0.25, 0)) &&
          fw_algebra_atan2_outside(h, FW_L(0)) == 0 && fw_algebra_atan_outside(h) == 0 && fw_algebra_acos_outside(h) == 0 &&
          same_bits((double)fw_algebra_atan(h), (double)fw_algebra_atan_lean(h)) &&
          same_bits((double)fw_algebra_asin(h), (double)fw_algebra_asin_lean(h)) &&
          same_bits((double)fw_algebra_acos_lean(h), (double)fw_algebra_acos(h)) &&
          same_bits((double)fw_algebra_atan2_lean(h, FW_L(1)), (double)fw_algebra_atan2(h, FW_L(1))),
          "fw_algebra_*: this build's functions", 0, 0, 0, 0);
    const fw_out_t nan_or = fw_or_nan((fw_out_t)0.5, FW_OUT_QNAN), kept = fw_or_nan((fw_out_t)0.5, 0);
    check(isnan(nan_or) && kept == 0.5, "fw_or_nan", 0.5, 0, (double)nan_or, NAN);
    static double out[1 << 16];
    check(fw_streaming(out, 1 << 16, 8) && !fw_streaming(out, 1 << 10, 8) && !fw_streaming(out + 1, 1 << 16, 4),
          "fw_streaming", 0, 0, 0, 0);
    fw_store_fence(1);
    check(FW_NEWTON_MAX_ITERATIONS > 0 && FW_BLOCK % 2 == 0, "the block", FW_BLOCK, 0, 0, 0);
}

int main(void)
{
    test_inverse_functions();
    test_outside();
    test_nan_and_flags();
    test_sincos();
    test_helpers();
    printf("%d checks, %d failed\n", checks, failures);
    return failures != 0;
}
