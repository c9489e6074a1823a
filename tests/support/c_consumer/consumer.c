/* A C user of the installed library (tests/runtime/test_c_interface.py builds it with CMake's
 * find_package, add_subdirectory, pkg-config and plain cc).  Reads lines
 *   x_w y_w theta_w x_t y_t theta_t L tol has_hint h_x h_y
 * and prints per line: the pipeline's code, J[4], estimate[7], then flexjac_step's code and
 * step[2] toward the tip + (1 mm, -0.5 mm), all %.17g. */
#include <stdio.h>

#include "flexjac_api.h"

int main(void) {
    double w[3], t[3], L, tol, h[2], J[4], est[FLEXJAC_N_ESTIMATE], target[2], step[2];
    int has_hint, k, code;
    while (scanf("%lf %lf %lf %lf %lf %lf %lf %lf %d %lf %lf", &w[0], &w[1], &w[2], &t[0], &t[1],
                 &t[2], &L, &tol, &has_hint, &h[0], &h[1]) == 11) {
        code = flexjac_pipeline(w, t, L, has_hint ? h : NULL, tol, J, est);
        printf("%d", code);
        for (k = 0; k < 4; ++k) printf(" %.17g", J[k]);
        for (k = 0; k < FLEXJAC_N_ESTIMATE; ++k) printf(" %.17g", est[k]);
        target[0] = t[0] + 1e-3;
        target[1] = t[1] - 5e-4;
        code = flexjac_step(w, t, target, L, has_hint ? h : NULL, tol, NULL, step, NULL);
        printf(" %d %.17g %.17g\n", code, step[0], step[1]);
    }
    /* bad input is a status, not a crash */
    code = flexjac_pipeline(w, t, 0.0, NULL, tol, J, NULL);
    printf("bad %d %s\n", code, flexjac_status_reason(code));
    code = flexjac_pipeline(NULL, t, L, NULL, tol, J, NULL);
    printf("null %d %s\n", code, flexjac_status_reason(code));
    return 0;
}
