/* csv.c — time-series CSV files (spec §7 columns), written atomically so
 * that no half-written file is ever left under its final name. */
#define _DEFAULT_SOURCE
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "output/output.h"

static char *join(const char *dir, const char *name, const char *prefix)
{
    size_t n = strlen(dir) + strlen(name) + strlen(prefix) + 16;
    char *p = malloc(n);
    if (p) snprintf(p, n, "%s/%s%s", dir, prefix, name);
    return p;
}

static const char *const header =
    "t [s],y [m],ydot [m/s],yddot [m/s^2],x [m],xdot [m/s],"
    "latch_normal [N],latch_friction [N],load_normal [N],load_friction [N],"
    "F_sp [N],F_motor [N],phase\n";

static const char *phase_name(int phase)
{
    switch (phase) {
    case 2: return "unlatching";
    case 3: return "actuation";
    case 5: return "direct";
    default: return "?";
    }
}

int lsa_csv_open(lsa_csv *c, const char *dir, const char *name)
{
    memset(c, 0, sizeof *c);
    c->path = join(dir, name, "");
    c->tmp_path = join(dir, name, ".tmp-");
    if (!c->path || !c->tmp_path) return -1;
    c->f = fopen(c->tmp_path, "w");
    if (!c->f) return -1;
    fputs(header, c->f);
    return 0;
}

int lsa_csv_row(const lsa_sample *r, void *csv)
{
    lsa_csv *c = csv;
    if (fprintf(c->f, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%s\n",
                r->t, r->y, r->ydot, r->yddot, r->x, r->xdot, r->latch_normal,
                r->latch_friction, r->load_normal, r->load_friction, r->spring_force,
                r->motor_force, phase_name(r->phase)) < 0)
        c->failed = 1;
    return c->failed ? -1 : 0;
}

static void release(lsa_csv *c)
{
    free(c->path);
    free(c->tmp_path);
    c->path = c->tmp_path = NULL;
}

int lsa_csv_commit(lsa_csv *c)
{
    int bad = c->failed || fflush(c->f) != 0 || fsync(fileno(c->f)) != 0;
    bad |= fclose(c->f) != 0;
    c->f = NULL;
    if (!bad) bad = rename(c->tmp_path, c->path) != 0;
    if (bad) unlink(c->tmp_path);
    release(c);
    return bad ? -1 : 0;
}

void lsa_csv_abort(lsa_csv *c)
{
    if (c->f) fclose(c->f);
    c->f = NULL;
    if (c->tmp_path) unlink(c->tmp_path);
    release(c);
}

int lsa_write_file_atomic(const char *dir, const char *name, const char *text, size_t len)
{
    lsa_csv c;
    memset(&c, 0, sizeof c);
    c.path = join(dir, name, "");
    c.tmp_path = join(dir, name, ".tmp-");
    if (!c.path || !c.tmp_path || !(c.f = fopen(c.tmp_path, "w"))) {
        release(&c);
        return -1;
    }
    c.failed = fwrite(text, 1, len, c.f) != len;
    return lsa_csv_commit(&c);
}
