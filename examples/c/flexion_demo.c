/* Using the generated C API from a C/C++ controller: no Python, no allocation.
 *
 *   cc -O2 -I generated/paper/c examples/c/flexion_demo.c generated/paper/c/flexjac.c \
 *      generated/paper/c/flexjac_api.c -lm -o flexion_demo
 *   ./flexion_demo x_w y_w theta_w x_t y_t theta_t L [x_port y_port]
 *
 * prints the path code, then J11 J12 J21 J22 a F_p/EI y_m(a) x_p y_p phi slope_difference
 * (%.17g), then the eq. (4) wrist step toward a target 1 mm further along +x.  The optional
 * port (m, world) is the fallback where the poses cannot locate it (straight shaft, ...).
 * Units and layouts: flexjac_api.h.  Exit status 0 with a usable J, 3 without, 2 bad input.
 */
#include <stdio.h>
#include <stdlib.h>

#include "flexjac_api.h"

int main(int argc, char **argv) {
    double wrist[3], tip[3], length, port[2], J[4], est[FLEXJAC_N_ESTIMATE], target[2], step[2];
    int i, code;
    if (argc != 8 && argc != 10) {
        fprintf(stderr, "usage: %s x_w y_w theta_w x_t y_t theta_t L [x_port y_port]\n", argv[0]);
        return 2;
    }
    for (i = 0; i < 3; ++i) wrist[i] = atof(argv[1 + i]);
    for (i = 0; i < 3; ++i) tip[i] = atof(argv[4 + i]);
    length = atof(argv[7]);
    if (argc == 10) {
        port[0] = atof(argv[8]);
        port[1] = atof(argv[9]);
    }

    code = flexjac_pipeline(wrist, tip, length, argc == 10 ? port : NULL,
                            FLEXJAC_DEFAULT_BENDING_TOL, J, est);
    if (code < 0) {
        fprintf(stderr, "refused: %s\n", flexjac_status_reason(code));
        return 2;
    }
    if (code >= FLEXJAC_PATH_NO_PORT_STRAIGHT) {
        fprintf(stderr, "no Jacobian (path %d): %s\n", code, flexjac_status_reason(code));
        return 3;
    }
    printf("%d\n", code);
    for (i = 0; i < 4; ++i) printf("%.17g ", J[i]);
    for (i = 0; i < FLEXJAC_N_ESTIMATE; ++i) printf("%.17g%c", est[i], i == 6 ? '\n' : ' ');

    /* eq. (4) with a Cartesian wrist (robot Jacobian NULL: J_r = I) */
    target[0] = tip[0] + 1e-3;
    target[1] = tip[1];
    code = flexjac_step(wrist, tip, target, length, argc == 10 ? port : NULL,
                        FLEXJAC_DEFAULT_BENDING_TOL, NULL, step, NULL);
    if (code < 0) {
        fprintf(stderr, "no step: %s\n", flexjac_status_reason(code));
        return 3;
    }
    printf("%.17g %.17g\n", step[0], step[1]);
    return 0;
}
