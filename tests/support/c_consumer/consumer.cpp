// A C++17 user of flexjac.hpp: the same input and output as consumer.c.
#include <cstdio>

#include "flexjac.hpp"

int main() {
    flexjac::Pose w{}, t{};
    double L = 0, tol = 0;
    flexjac::Point h{};
    int has_hint = 0;
    // scanf, not iostream: it reads "nan" (a refused input is part of the test)
    while (std::scanf("%lf %lf %lf %lf %lf %lf %lf %lf %d %lf %lf", &w[0], &w[1], &w[2], &t[0],
                      &t[1], &t[2], &L, &tol, &has_hint, &h[0], &h[1]) == 11) {
        std::optional<flexjac::Point> hint;
        if (has_hint) hint = h;
        const flexjac::Result r = flexjac::flexion_jacobian(w, t, L, hint, tol);
        std::printf("%d", r.status);
        for (double v : r.J) std::printf(" %.17g", v);
        for (double v : r.estimate) std::printf(" %.17g", v);
        const flexjac::Step s = flexjac::controller_step(w, t, {t[0] + 1e-3, t[1] - 5e-4}, L, hint,
                                                         std::nullopt, tol);
        std::printf(" %d %.17g %.17g\n", s.status, s.step[0], s.step[1]);
    }
    const flexjac::Result bad = flexjac::flexion_jacobian(w, t, 0.0);  // refused: length
    std::printf("bad %d %s\n", bad.status, bad.reason());
    return bad.refused() && static_cast<flexjac::Refusal>(bad.status) == flexjac::Refusal::BadLength
               ? 0 : 1;
}
