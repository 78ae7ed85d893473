/* system.c — instantiating a set of components (system.h). */
#include "system/system.h"

#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

/* ---- the host table handed to plugins (plugin.h, lamsa_host) ---- */

static void host_log(void *context, lamsa_log_level level, const char *format, ...)
{
    lsa_host_context *hc = context;
    if (level > LAMSA_LOG_WARNING) return;
    char text[1024];
    va_list ap;
    va_start(ap, format);
    vsnprintf(text, sizeof text, format, ap);
    va_end(ap);
    if (level == LAMSA_LOG_ERROR) {
        hc->errors++;
        lsa_diag_error(hc->diag, (lsa_pos){0}, "%s (%s): %s", hc->role, hc->name, text);
    } else {
        lsa_diag_warning(hc->diag, (lsa_pos){0}, "%s (%s): %s", hc->role, hc->name, text);
    }
}

static void host_error(void *context, const char *parameter, const char *format, ...)
{
    lsa_host_context *hc = context;
    char text[1024];
    va_list ap;
    va_start(ap, format);
    vsnprintf(text, sizeof text, format, ap);
    va_end(ap);
    hc->errors++;
    if (parameter)
        lsa_diag_error(hc->diag, (lsa_pos){0}, "%s (%s): parameter '%s': %s", hc->role, hc->name,
                       parameter, text);
    else
        lsa_diag_error(hc->diag, (lsa_pos){0}, "%s (%s): %s", hc->role, hc->name, text);
}

void lsa_part_unexplained(const lsa_system *sys, lsa_role role, const char *call)
{
    const lsa_part *p = &sys->part[role];
    lsa_diag_error(p->host_context.diag, (lsa_pos){0}, "%s (%s, %s): %s failed without a reason",
                   p->host_context.role, p->host_context.name, p->file ? p->file : "?", call);
}

/* The component's breakpoints (plugin.h); more than the host has room for
 * is an error, not a silent cut. */
static int read_breakpoints(lsa_part *p, lsa_diag *diag)
{
    p->nbreakpoints = 0;
    if (!p->desc->breakpoints) return 0;
    uint32_t n = p->desc->breakpoints(p->self, p->breakpoints, LSA_MAX_BREAKPOINTS);
    if (n > LSA_MAX_BREAKPOINTS) {
        lsa_diag_error(diag, (lsa_pos){0},
                       "%s (%s): breakpoints() reports %u breakpoints; at most %d are supported",
                       p->host_context.role, p->host_context.name, n, LSA_MAX_BREAKPOINTS);
        return -1;
    }
    p->nbreakpoints = n;
    return 0;
}

static int create_part(lsa_system *sys, lsa_role role, const lsa_system_spec *spec, lsa_diag *diag)
{
    lsa_part *p = &sys->part[role];
    p->desc = spec->component[role];
    p->file = spec->file[role];
    p->host_context = (lsa_host_context){diag, lsa_role_name(role), p->desc->name, 0};
    p->host = (lamsa_host){sizeof(lamsa_host), LAMSA_ABI_MAJOR, LAMSA_ABI_MINOR,
                           &p->host_context,   host_log,        host_error};
    p->self = p->desc->create(&p->host, spec->values[role]);
    if (!p->self) {
        if (!p->host_context.errors) lsa_part_unexplained(sys, role, "create");
        return -1;
    }
    p->nstates = p->desc->state_count ? p->desc->state_count(p->self) : 0;
    return read_breakpoints(p, diag);
}

static void read_properties(lsa_system *sys)
{
    const lsa_part *latch = &sys->part[LSA_ROLE_LATCH];
    memset(&sys->latch, 0, sizeof sys->latch);
    sys->latch.struct_size = sizeof sys->latch;
    sys->latch.max_latching_dist = 1.0 / 0.0;
    const lamsa_latch_api *api = latch->desc->latch;
    api->properties(latch->self, &sys->latch);
    sys->friction_law = lsa_latch_law_of(api);
    const lsa_part *spring = &sys->part[LSA_ROLE_SPRING];
    sys->spring_mass = spring->desc->spring->mass(spring->self);
    const lsa_part *load = &sys->part[LSA_ROLE_LOAD];
    const lamsa_load_api *load_api = load->desc->load;
    sys->ema = load_api->ema(load->self);
    size_t size = load_api->struct_size;
    sys->geometric_force =
        size > offsetof(lamsa_load_api, geometric_force) ? load_api->geometric_force : NULL;
    sys->end_kinematics =
        size > offsetof(lamsa_load_api, end_kinematics) ? load_api->end_kinematics : NULL;
    sys->kinetic_energy =
        size > offsetof(lamsa_load_api, kinetic_energy) ? load_api->kinetic_energy : NULL;
}

/* The solver's state vector has room for LSA_MAX_COMPONENT_STATES. */
static int states_fit(const lsa_system *sys, lsa_diag *diag)
{
    const lsa_part *spring = &sys->part[LSA_ROLE_SPRING];
    const lsa_part *um = &sys->part[LSA_ROLE_UNLATCHING_MOTOR];
    const lsa_part *lm = &sys->part[LSA_ROLE_LOADING_MOTOR];
    uint64_t together = (uint64_t)spring->nstates + um->nstates; /* no uint32_t wrap */
    if (together > LSA_MAX_COMPONENT_STATES) {
        lsa_diag_error(diag, (lsa_pos){0},
                       "spring (%s) and unlatching_motor (%s) declare %llu internal states "
                       "together; at most %d are supported",
                       spring->desc->name, um->desc->name, (unsigned long long)together,
                       LSA_MAX_COMPONENT_STATES);
        return 0;
    }
    if (lm->nstates > LSA_MAX_COMPONENT_STATES) {
        lsa_diag_error(diag, (lsa_pos){0},
                       "loading_motor (%s) declares %u internal states; at most %d are supported",
                       lm->desc->name, lm->nstates, LSA_MAX_COMPONENT_STATES);
        return 0;
    }
    return 1;
}

int lsa_system_create(lsa_system *sys, const lsa_system_spec *spec, lsa_diag *diag)
{
    memset(sys, 0, sizeof *sys);
    for (int r = 0; r < LSA_ROLE_COUNT; r++)
        if (create_part(sys, (lsa_role)r, spec, diag) != 0) {
            lsa_system_destroy(sys);
            return -1;
        }
    if (!states_fit(sys, diag)) {
        lsa_system_destroy(sys);
        return -1;
    }
    read_properties(sys);
    return 0;
}

void lsa_system_destroy(lsa_system *sys)
{
    for (int r = 0; r < LSA_ROLE_COUNT; r++)
        if (sys->part[r].self) sys->part[r].desc->destroy(sys->part[r].self);
    memset(sys, 0, sizeof *sys);
}

void lsa_end_kinematics(const lsa_system *s, double y, double ydot, double yddot,
                        lamsa_end_kinematics *out)
{
    if (s->end_kinematics) {
        s->end_kinematics(s->part[LSA_ROLE_LOAD].self, y, ydot, yddot, out);
        return;
    }
    /* model.md §6.4, point_mass: displacement y/EMA, v = ẏ/EMA, a = ÿ/EMA */
    *out = (lamsa_end_kinematics){y / s->ema, ydot / s->ema, yddot / s->ema};
}

double lsa_load_kinetic_energy(const lsa_system *s, double y, double ydot)
{
    if (s->kinetic_energy) return s->kinetic_energy(s->part[LSA_ROLE_LOAD].self, y, ydot);
    return 0.5 * lsa_load_mass(s, y) * ydot * ydot; /* model.md §7 KE_max */
}
