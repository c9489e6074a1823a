/* A 1 kHz servo-loop skeleton over the generated C API, against a simulated plant.
 *
 *   cc -std=c99 -O2 -I generated/paper/c examples/c/servo_loop.c generated/paper/c/flexjac.c \
 *      generated/paper/c/flexjac_api.c -lm -o servo_loop
 *   ./servo_loop [STEPS [--realtime]]        (default 1000000 steps, free-running)
 *
 * The plant is the generated forward model (flexjac_forward_port_force): a shaft of length
 * L pinned at the wrist, through a port fixed at PORT, loaded with a fixed F_p/EI.  Each
 * period the controller reads the wrist and tip poses (x, y, theta; m, rad) off the plant,
 * computes the eq. (4) step toward the target with flexjac_step (the flexion Jacobian, or
 * the lever about the calibrated port where the poses cannot locate it) and commands the
 * wrist.  The target moves on a slow circle (radius 2 mm, period 2 s) around a point a
 * few mm from the start, so every step does the same work as a real loop.
 *
 * Each controller step (read the poses -> flexjac_step -> new wrist command; the plant's
 * simulation excluded) is timed with clock_gettime(CLOCK_MONOTONIC).  At the end it prints
 * the step-time percentiles and the tracking error, then one JSON line with the same
 * figures (read by `python -m benchmarks`).  --realtime sleeps to each 1 ms period
 * (clock_nanosleep, TIMER_ABSTIME) as a real loop would; without it the loop runs free.
 * Exit status: 0, 1 when the loop did not converge or a step was refused, 2 bad usage.
 */
#define _POSIX_C_SOURCE 200112L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "flexjac_api.h"

#define PERIOD_NS 1000000L                 /* 1 kHz */
static const double LENGTH = 0.355;        /* m */
static const double PORT[2] = {0.0, 0.0};  /* m, world: the calibrated port (the hint too) */
static const double FORCE_OVER_EI = 4.288; /* 1/m^2, F_p / EI at the port */

/* The simulated plant: wrist position -> measured wrist and tip poses. 0 on success. */
static int plant(const double wrist_xy[2], double wrist[3], double tip[3]) {
    double out[6], c = FORCE_OVER_EI, L = LENGTH;
    const double *arg[4] = {wrist_xy, PORT, &c, &L};
    double *res[1] = {out};
    flexjac_forward_port_force(arg, res, 0, 0, 0);
    wrist[0] = wrist_xy[0];
    wrist[1] = wrist_xy[1];
    wrist[2] = out[3];
    tip[0] = out[0];
    tip[1] = out[1];
    tip[2] = out[2];
    return fabs(out[5]) < 1e-9 ? 0 : 1; /* residual of eq. (18) */
}

static long long ns_between(const struct timespec *a, const struct timespec *b) {
    return (long long)(b->tv_sec - a->tv_sec) * 1000000000LL + (b->tv_nsec - a->tv_nsec);
}

static int by_value(const void *x, const void *y) {
    long long a = *(const long long *)x, b = *(const long long *)y;
    return (a > b) - (a < b);
}

int main(int argc, char **argv) {
    long steps = 1000000, k, converged_at = -1;
    int realtime = 0, worst_code = 0;
    if (argc > 1) steps = atol(argv[1]);
    if (argc > 2) realtime = strcmp(argv[2], "--realtime") == 0;
    if (steps < 10 || argc > 3 || (argc > 2 && !realtime)) {
        fprintf(stderr, "usage: %s [STEPS >= 10 [--realtime]]\n", argv[0]);
        return 2;
    }
    long long *dt = malloc((size_t)steps * sizeof *dt); /* once, before the loop */
    if (!dt) return 2;

    double cmd[2] = {-0.25, 0.0}, wrist[3], tip[3], step[2], target[2], centre[2];
    double err = 0.0, max_late_err = 0.0, last[10] = {0}; /* the last step's inputs and output */
    if (plant(cmd, wrist, tip)) return 1;
    centre[0] = tip[0] + 0.003;
    centre[1] = tip[1] - 0.002;
    struct timespec t0, t1, next;
    clock_gettime(CLOCK_MONOTONIC, &next);
    for (k = 0; k < steps; ++k) {
        double phase = 6.283185307179586 * (double)k / 2000.0; /* 2 s period */
        target[0] = centre[0] + 0.002 * cos(phase);
        target[1] = centre[1] + 0.002 * sin(phase);

        clock_gettime(CLOCK_MONOTONIC, &t0);
        int code = flexjac_step(wrist, tip, target, LENGTH, PORT, FLEXJAC_DEFAULT_BENDING_TOL,
                                NULL, step, NULL);
        if (code >= 0 && code < FLEXJAC_PATH_NO_PORT_STRAIGHT) {
            cmd[0] += step[0];
            cmd[1] += step[1];
        }
        clock_gettime(CLOCK_MONOTONIC, &t1);
        dt[k] = ns_between(&t0, &t1);
        if (code != 0 && worst_code == 0) worst_code = code;
        if (code < 0 || code >= FLEXJAC_PATH_NO_PORT_STRAIGHT) {
            fprintf(stderr, "step %ld refused: %s\n", k, flexjac_status_reason(code));
            free(dt);
            return 1;
        }

        memcpy(last, wrist, 3 * sizeof(double));
        memcpy(last + 3, tip, 3 * sizeof(double));
        memcpy(last + 6, target, 2 * sizeof(double));
        memcpy(last + 8, step, 2 * sizeof(double));
        if (plant(cmd, wrist, tip)) {
            fprintf(stderr, "step %ld: the plant's eq. (18) did not converge\n", k);
            free(dt);
            return 1;
        }
        err = hypot(tip[0] - target[0], tip[1] - target[1]); /* the target this step aimed at */
        if (converged_at < 0 && err < 1e-7) converged_at = k;
        if (k >= steps / 2 && err > max_late_err) max_late_err = err;
        if (realtime) {
            next.tv_nsec += PERIOD_NS;
            if (next.tv_nsec >= 1000000000L) { next.tv_nsec -= 1000000000L; ++next.tv_sec; }
            clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, NULL);
        }
    }
    qsort(dt, (size_t)steps, sizeof *dt, by_value);
    long long p50 = dt[steps / 2], p99 = dt[(steps * 99) / 100], max = dt[steps - 1];
    double mean = 0.0;
    for (k = 0; k < steps; ++k) mean += (double)dt[k] / (double)steps;
    free(dt);
    int ok = converged_at >= 0 && max_late_err < 1e-7;
    printf("servo_loop: %ld steps at %s, L = %g m, port (%g, %g) m, F_p/EI = %g 1/m^2\n", steps,
           realtime ? "1 kHz" : "full speed (free-running)", LENGTH, PORT[0], PORT[1],
           FORCE_OVER_EI);
    printf("step time (flexjac_step + command): p50 %lld ns, p99 %lld ns, max %lld ns, mean %.1f ns\n",
           p50, p99, max, mean);
    printf("tracking: first within 1e-7 m at step %ld; max error over the second half %.3g m; %s\n",
           converged_at, max_late_err, ok ? "converged" : "NOT CONVERGED");
    printf("{\"steps\": %ld, \"realtime\": %s, \"p50_ns\": %lld, \"p99_ns\": %lld, \"max_ns\": %lld, "
           "\"mean_ns\": %.1f, \"converged_at_step\": %ld, \"max_error_second_half_m\": %.6g, "
           "\"final_error_m\": %.6g, \"first_nonzero_code\": %d, \"converged\": %s, "
           "\"length_m\": %.17g, \"port_m\": [%.17g, %.17g], \"last\": {\"wrist\": [%.17g, %.17g, %.17g], "
           "\"tip\": [%.17g, %.17g, %.17g], \"target\": [%.17g, %.17g], \"step\": [%.17g, %.17g]}}\n",
           steps, realtime ? "true" : "false", p50, p99, max, mean, converged_at, max_late_err,
           err, worst_code, ok ? "true" : "false", LENGTH, PORT[0], PORT[1], last[0], last[1],
           last[2], last[3], last[4], last[5], last[6], last[7], last[8], last[9]);
    return ok ? 0 : 1;
}
