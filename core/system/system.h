/* system.h — one set of components instantiated for one thread: the five
 * plugin instances, created from their descriptors and parameter values
 * (no model file: the application layer makes the spec), the host table
 * each was created with, and the properties that do not change during a
 * simulation. */
#ifndef LSA_SYSTEM_H
#define LSA_SYSTEM_H

#include <math.h>
#include <stddef.h>

#include "base/diag.h"
#include "host/registry.h"

#define LSA_MAX_BREAKPOINTS 16
/* Internal ODE states the solver carries beside the mechanical state (3
 * during unlatching), per integrated phase: the spring's and unlatching
 * motor's together, or the loading motor's (solver/phase.h LSA_MAX_DIM). */
#define LSA_MAX_COMPONENT_STATES 13

/* The host side of one instance: what its host->log/error report to. */
typedef struct lsa_host_context {
    lsa_diag *diag;   /* where errors go (may change per run)       */
    const char *role; /* "latch", ...                                */
    const char *name; /* component name                              */
    int errors;       /* errors this instance reported               */
} lsa_host_context;

typedef struct lsa_part {
    const lamsa_component *desc;
    const char *file; /* the plugin's file, for messages */
    lamsa_instance *self;
    lamsa_host host;
    lsa_host_context host_context;
    uint32_t nstates; /* internal ODE states          */
    uint32_t nbreakpoints;
    double breakpoints[LSA_MAX_BREAKPOINTS];
} lsa_part;

/* A latch's friction law (lamsa_latch_api.friction, ABI 1.2). */
typedef int (*lsa_friction_fn)(const lamsa_instance *self, uint32_t which, double normal_force,
                               lamsa_friction *f);

typedef struct lsa_system {
    lsa_part part[LSA_ROLE_COUNT];
    lamsa_latch_properties latch; /* m_L, μ, v0, latching distances, width */
    double spring_mass;           /* kg                                    */
    double ema;                   /* load's effective mechanical advantage */
    /* The latch's friction law (ABI 1.2), or NULL: Coulomb with latch.mu
     * (model.md §9). */
    lsa_friction_fn friction_law;
    /* The load's optional functions (ABI 1.1), or NULL: read once here,
     * not at every evaluation (a point mass has none). */
    double (*geometric_force)(const lamsa_instance *self, double y, double ydot);
    void (*end_kinematics)(const lamsa_instance *self, double y, double ydot, double yddot,
                           lamsa_end_kinematics *out);
    double (*kinetic_energy)(const lamsa_instance *self, double y, double ydot);
} lsa_system;

/* What a system is made of: per role a component and its parameter values
 * (desc->param_count of them, as create takes them). */
typedef struct lsa_system_spec {
    const lamsa_component *component[LSA_ROLE_COUNT];
    const double *values[LSA_ROLE_COUNT];
    const char *file[LSA_ROLE_COUNT]; /* the plugins' files, for messages (may be NULL) */
} lsa_system_spec;

/* Creates every instance; on failure reports (naming role, component and
 * parameter) and returns -1 with nothing left to destroy. */
int lsa_system_create(lsa_system *sys, const lsa_system_spec *spec, lsa_diag *diag);
void lsa_system_destroy(lsa_system *sys);

/* Reports that a part's `call` ("create", "prepare") failed without
 * telling the host why (host->error), naming role, component and file. */
void lsa_part_unexplained(const lsa_system *sys, lsa_role role, const char *call);

/* ---- thin, inlined accessors in physical terms ---- */

static inline const lsa_part *lsa_loading_motor(const lsa_system *s)
{
    return &s->part[LSA_ROLE_LOADING_MOTOR];
}
static inline const lsa_part *lsa_unlatching_motor(const lsa_system *s)
{
    return &s->part[LSA_ROLE_UNLATCHING_MOTOR];
}

/* F_sp(t, y, ẏ, z): spring force, positive towards y = 0 (model.md §1). */
static inline double lsa_spring_force(const lsa_system *s, double t, double y, double ydot,
                                      const double *z)
{
    const lsa_part *p = &s->part[LSA_ROLE_SPRING];
    return p->desc->spring->force(p->self, t, y, ydot, z);
}

/* F(t, x_m, ẋ_m, z) of a motor part. */
static inline double lsa_motor_force(const lsa_part *p, double t, double x, double xdot,
                                     const double *z)
{
    return p->desc->motor->force(p->self, t, x, xdot, z);
}

static inline double lsa_motor_range(const lsa_part *p) { return p->desc->motor->range(p->self); }

static inline int lsa_latch_geometry(const lsa_system *s, double x, lamsa_latch_geometry *g)
{
    const lsa_part *p = &s->part[LSA_ROLE_LATCH];
    return p->desc->latch->geometry(p->self, x, g);
}

/* A latch table's friction law: its `friction` where the table is of ABI
 * 1.2 or later and sets it, else NULL (Coulomb with mu, model.md §9). */
static inline lsa_friction_fn lsa_latch_law_of(const lamsa_latch_api *api)
{
    return api->struct_size >= offsetof(lamsa_latch_api, friction) + sizeof api->friction
               ? api->friction
               : NULL;
}

/* φ_s or φ_k (LAMSA_FRICTION_*) of the latch's law at F_N (model.md §9);
 * only for a system with a friction_law. */
static inline int lsa_latch_friction(const lsa_system *s, uint32_t which, double normal_force,
                                     lamsa_friction *f)
{
    const lsa_part *p = &s->part[LSA_ROLE_LATCH];
    return s->friction_law(p->self, which, normal_force, f);
}

/* m_load(y), the load's effective mass (model.md §6.4). */
static inline double lsa_load_mass(const lsa_system *s, double y)
{
    const lsa_part *p = &s->part[LSA_ROLE_LOAD];
    return p->desc->load->effective_mass(p->self, y);
}

/* Velocity-dependent generalised force of the lever geometry (0 for a
 * point mass). */
static inline double lsa_load_geometric_force(const lsa_system *s, double y, double ydot)
{
    return s->geometric_force ? s->geometric_force(s->part[LSA_ROLE_LOAD].self, y, ydot) : 0.0;
}

/* The load's range (ABI 1.1; +inf for a 1.0 plugin or without one). */
static inline double lsa_load_range(const lsa_system *s)
{
    const lsa_part *p = &s->part[LSA_ROLE_LOAD];
    const lamsa_load_api *api = p->desc->load;
    return api->struct_size > offsetof(lamsa_load_api, range) && api->range ? api->range(p->self)
                                                                            : (double)INFINITY;
}

/* Power into the load and lever, W: d(KE)/dt = ẏ (m_load(y) ÿ - F_geo)
 * (model.md §7 P = m_load ÿ ẏ for a point mass, where F_geo = 0). */
static inline double lsa_load_power(const lsa_system *s, double y, double ydot, double yddot)
{
    return ydot * (lsa_load_mass(s, y) * yddot - lsa_load_geometric_force(s, y, ydot));
}

/* Kinematics at the end mass (model.md §6.4, §7). */
void lsa_end_kinematics(const lsa_system *s, double y, double ydot, double yddot,
                        lamsa_end_kinematics *out);
/* Kinetic energy of load and lever, J (model.md §7 KE). */
double lsa_load_kinetic_energy(const lsa_system *s, double y, double ydot);

#endif
