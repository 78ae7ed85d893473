/* contour.c — the z = 0 line over a grid by marching squares; see plot.h.
 * Points are written "x,y" (the scripts read comma-separated data). */
#include <math.h>

#include "plot/plot.h"

typedef struct point {
    double x, y;
} point;

static double along(double a, double b, double t, int log_axis)
{
    return log_axis ? a * pow(b / a, t) : a + (b - a) * t;
}

/* Where z crosses 0 on the edge from (xa, ya, za) to (xb, yb, zb). */
static point crossing(double xa, double ya, double za, double xb, double yb, double zb, int xlog,
                      int ylog)
{
    double t = za / (za - zb);
    return (point){along(xa, xb, t, xlog), along(ya, yb, t, ylog)};
}

static void segment(FILE *f, point a, point b)
{
    fprintf(f, "%.10g,%.10g\n%.10g,%.10g\n\n", a.x, a.y, b.x, b.y);
}

size_t lsa_contour_zero(FILE *f, const double *x, size_t nx, int xlog, const double *y, size_t ny,
                        int ylog, const double *z)
{
    size_t count = 0;
    for (size_t i = 0; i + 1 < nx; i++)
        for (size_t j = 0; j + 1 < ny; j++) {
            /* corners counter-clockwise: 0 (i,j) 1 (i+1,j) 2 (i+1,j+1) 3 (i,j+1) */
            double cx[4] = {x[i], x[i + 1], x[i + 1], x[i]};
            double cy[4] = {y[j], y[j], y[j + 1], y[j + 1]};
            double cz[4] = {z[i * ny + j], z[(i + 1) * ny + j], z[(i + 1) * ny + j + 1],
                            z[i * ny + j + 1]};
            if (!isfinite(cz[0]) || !isfinite(cz[1]) || !isfinite(cz[2]) || !isfinite(cz[3]))
                continue;
            /* crossings on the edges k -> k+1 whose ends lie on opposite sides */
            point p[4];
            int n = 0;
            for (int k = 0; k < 4; k++) {
                int m = (k + 1) % 4;
                if ((cz[k] >= 0) != (cz[m] >= 0)) {
                    p[n] = crossing(cx[k], cy[k], cz[k], cx[m], cy[m], cz[m], xlog, ylog);
                    n++;
                }
            }
            if (n == 2) {
                segment(f, p[0], p[1]);
                count++;
            } else if (n == 4) {
                /* a saddle: the centre's sign decides which corners join */
                double centre = (cz[0] + cz[1] + cz[2] + cz[3]) / 4;
                int corner0_with_centre = (centre >= 0) == (cz[0] >= 0);
                if (corner0_with_centre) {
                    /* corner 0's region reaches the centre: cut off corners 1 and 3 */
                    segment(f, p[0], p[1]);
                    segment(f, p[2], p[3]);
                } else {
                    /* cut off corners 0 and 2 */
                    segment(f, p[3], p[0]);
                    segment(f, p[1], p[2]);
                }
                count += 2;
            }
        }
    return count;
}
