/* A C user of the installed library's 3-D model (tests/runtime/test_c_interface.py).  Reads lines
 *   x_w y_w z_w qx_w qy_w qz_w qw_w x_t y_t z_t qx_t qy_t qz_t qw_t L tol
 * (positions m, unit quaternions scalar last, sensor -> world, +z along the shaft toward the
 * tip) and prints per line: the path code, J[9] and W[9] (row-major, world frame), %.17g. */
#include <stdio.h>

#include "flexjac_threed_api.h"

int main(void) {
    double w[7], t[7], L, tol, out[FLEXJAC_THREED_N_OUT];
    int k, code;
    while (scanf("%lf %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf", &w[0], &w[1],
                 &w[2], &w[3], &w[4], &w[5], &w[6], &t[0], &t[1], &t[2], &t[3], &t[4], &t[5], &t[6],
                 &L, &tol) == 16) {
        code = flexjac_threed_flexion_jacobian(w, t, L, NULL, NULL, tol, out);
        printf("%d", code);
        for (k = 0; k < 9; ++k) printf(" %.17g", out[FLEXJAC_THREED_OUT_J + k]);
        for (k = 0; k < 9; ++k) printf(" %.17g", out[FLEXJAC_THREED_OUT_W + k]);
        printf("\n");
    }
    /* bad input is a status, not a crash */
    code = flexjac_threed_flexion_jacobian(w, t, 0.0, NULL, NULL, tol, out);
    printf("bad %d %s\n", code, flexjac_threed_status_reason(code));
    return 0;
}
