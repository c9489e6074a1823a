/* Using the generated C from a C/C++ controller: no Python, no allocation.
 *
 *   cc -O2 -I generated/paper/c examples/c/flexion_demo.c generated/paper/c/flexjac.c -lm -o flexion_demo
 *   ./flexion_demo x_w y_w theta_w x_t y_t theta_t L
 *
 * prints J11 J12 J21 J22 a F_p/EI y_m(a) x_p y_p phi slope_difference (the
 * outputs of flexjac_flexion_jacobian, %.17g), then the eq. (4) wrist step
 * toward a target 1 mm further along +x.  The degenerate cases (straight shaft,
 * port outside the shaft) are the caller's to check, as here.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "flexjac.h"

int main(int argc, char **argv) {
    if (argc != 8) {
        fprintf(stderr, "usage: %s x_w y_w theta_w x_t y_t theta_t L\n", argv[0]);
        return 2;
    }
    double wrist[3], tip[3], length, out[11];
    for (int i = 0; i < 3; ++i) wrist[i] = atof(argv[1 + i]);
    for (int i = 0; i < 3; ++i) tip[i] = atof(argv[4 + i]);
    length = atof(argv[7]);

    /* Caller-owned argument/result pointer arrays; this function needs no work memory
     * (flexjac_flexion_jacobian_SZ_IW == flexjac_flexion_jacobian_SZ_W == 0). */
    const double *arg[flexjac_flexion_jacobian_SZ_ARG] = {wrist, tip, &length};
    double *res[flexjac_flexion_jacobian_SZ_RES] = {out};
    if (flexjac_flexion_jacobian(arg, res, 0, 0, 0) != 0) return 1;

    double a = out[4], slope_difference = out[10];
    if (!(fabs(slope_difference) > 1e-9) || !(a > 0 && a < length)) {
        fprintf(stderr, "straight shaft or port outside the shaft: use the lever about a known port\n");
        return 3;
    }
    for (int i = 0; i < 11; ++i) printf("%.17g%c", out[i], i == 10 ? '\n' : ' ');

    /* eq. (4) with a Cartesian wrist (J_r = I): dp_w = J^-1 (p_desired - p_t) */
    double ex = 1e-3, ey = 0.0, det = out[0] * out[3] - out[1] * out[2];
    printf("%.17g %.17g\n", (out[3] * ex - out[1] * ey) / det, (-out[2] * ex + out[0] * ey) / det);
    return 0;
}
