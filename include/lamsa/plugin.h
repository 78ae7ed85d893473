/* SPDX-License-Identifier: MIT */
/*
 * lamsa/plugin.h — the lamsa component plugin ABI, version 1.2.
 *
 * A lamsa plugin is a shared module (.so) exporting exactly one symbol,
 * LAMSA_PLUGIN_ENTRY (`lamsa_plugin_descriptor`).  The host calls it with
 * index 0, 1, 2, ... and it returns one component descriptor per index,
 * then NULL (the LV2 / LADSPA pattern).  Descriptors are static, immutable
 * data: a plugin has no writable globals, constructors or destructors, and
 * links nothing of lamsa — every service it needs (logging, error
 * reporting) arrives through the `lamsa_host` table handed to `create`
 * (the SQLite-extension / PipeWire-support pattern).
 *
 * Versioning.  Every versioned struct begins with its size in bytes (and
 * the descriptor with the ABI major and minor it was built against).
 * - A new MINOR version only ever appends fields at the END of a struct
 *   (and documents them as "since 1.N").  A host reads a field only if the
 *   struct_size the plugin declared covers it; fields beyond are taken as
 *   absent (NULL / 0).  So a plugin built against 1.0 keeps loading in a
 *   1.N host, and the host refuses a plugin whose minor is newer than its
 *   own (it could rely on host behaviour the host lacks).
 * - A new MAJOR version may change anything; the host refuses other majors.
 *
 * Lifecycle of an instance (FMI-style state machine, simplified):
 *     describe (read the descriptor) → create(host, values)
 *       → [prepare(loaded state)]      once per LaMSA simulation, after loading
 *       → force / geometry / ... calls  any number, from ONE thread
 *       → destroy
 * If create succeeded, destroy must be called.  `create` validates
 * cross-parameter constraints and returns NULL after reporting why through
 * host->error.  Evaluation functions are pure functions of their arguments
 * and the instance's parameters (and what prepare stored): they return a
 * finite number, or NaN when the arguments are outside the component's
 * domain; the host turns a NaN into a status naming the component.
 *
 * Threading.  Descriptors and parameter tables are immutable and may be
 * read from any thread.  An instance belongs to one thread at a time; the
 * host creates one instance per thread (per simulation) and never calls
 * one instance concurrently.
 *
 * Units: SI everywhere (m, s, kg, N, J, W).  Signs: see docs/plugin-abi.md
 * and docs/model.md §1: a spring's force is positive when it
 * pushes the load towards y = 0 (the loaded spring sits at y0 < 0); a
 * motor's coordinate is its contraction x_m ≥ 0 and its force pulls in the
 * contraction direction.
 */
#ifndef LAMSA_PLUGIN_H
#define LAMSA_PLUGIN_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ABI version this header describes.
 *   1.0  the first ABI
 *   1.1  lamsa_load_api.range appended (a lever's geometric limit bounds
 *        the loading search, like a spring's or motor's range)
 *   1.2  lamsa_latch_api.friction appended (a latch's friction law,
 *        model.md §9) */
#define LAMSA_ABI_MAJOR 1u
#define LAMSA_ABI_MINOR 2u

/* Name of the one exported entry symbol, and how to export it.  Build
 * plugins with -fvisibility=hidden so this is the only exported symbol. */
#define LAMSA_PLUGIN_ENTRY_NAME "lamsa_plugin_descriptor"
#ifndef LAMSA_PLUGIN_ENTRY /* a host linking plugins in statically renames it */
#define LAMSA_PLUGIN_ENTRY lamsa_plugin_descriptor
#endif
#if defined(__GNUC__) || defined(__clang__)
#define LAMSA_EXPORT __attribute__((visibility("default")))
#define LAMSA_PRINTF(fmt, args) __attribute__((format(printf, fmt, args)))
#else
#define LAMSA_EXPORT
#define LAMSA_PRINTF(fmt, args)
#endif

/* ------------------------------------------------------------------ */
/* Statuses                                                             */
/* ------------------------------------------------------------------ */

/* Outcome of a simulation, and of the few plugin functions that can
 * decide one (prepare).  Physical outcomes are results, not errors. */
typedef enum lamsa_status {
    LAMSA_STATUS_OK = 0,             /* ran to take-off                     */
    LAMSA_STATUS_LOADING_FAILED = 1, /* the spring could not be latched     */
    LAMSA_STATUS_LATCH_STUCK = 2,    /* the latch cannot (or stops) moving  */
    LAMSA_STATUS_FRICTION_JAM = 3,   /* eq. (2) has no unique solution      */
    LAMSA_STATUS_NO_FORCE = 4,       /* direct actuation: motor never pulls */
    LAMSA_STATUS_SOLVER_FAILED = 5,  /* integration failed / no take-off    */
    LAMSA_STATUS_PLUGIN_FAILED = 6,  /* host-reported, never returned by a
                                        plugin: with --isolate, the process
                                        running a simulation crashed, exited
                                        or timed out                        */
    LAMSA_STATUS_ERROR = -1          /* invalid input; reported via host    */
} lamsa_status;

/* ------------------------------------------------------------------ */
/* Host services (handed to create; append-only, like sqlite3_api)      */
/* ------------------------------------------------------------------ */

typedef enum lamsa_log_level {
    LAMSA_LOG_ERROR = 0,
    LAMSA_LOG_WARNING = 1,
    LAMSA_LOG_INFO = 2,
    LAMSA_LOG_DEBUG = 3
} lamsa_log_level;

typedef struct lamsa_host {
    uint32_t struct_size; /* sizeof(lamsa_host) of the host          */
    uint32_t abi_major;   /* the host's ABI version                  */
    uint32_t abi_minor;
    void *context; /* opaque; pass back to the functions below */
    /* A message for the user's log.  printf-style. */
    void (*log)(void *context, lamsa_log_level level, const char *format, ...) LAMSA_PRINTF(3, 4);
    /* Report why create/prepare failed.  `parameter` names the offending
     * parameter (as in the parameter table), or is NULL. */
    void (*error)(void *context, const char *parameter, const char *format, ...) LAMSA_PRINTF(3, 4);
} lamsa_host;

/* ------------------------------------------------------------------ */
/* Parameters: a static table per component (LADSPA ports / FMI vars)  */
/* ------------------------------------------------------------------ */

#define LAMSA_PARAM_REQUIRED 0x1u       /* no default: the model must set it     */
#define LAMSA_PARAM_INF_OK 0x2u         /* +inf (YAML .inf) is accepted          */
#define LAMSA_PARAM_BOOLEAN 0x4u        /* 0 or 1; YAML true/false               */
#define LAMSA_PARAM_MIN_EXCLUSIVE 0x8u  /* value must be > min (else ≥ min)      */
#define LAMSA_PARAM_MAX_EXCLUSIVE 0x10u /* value must be < max (else ≤ max)      */
/* optional, default derived by the plugin from others: the host passes
 * NaN when absent; doc says how */
#define LAMSA_PARAM_DERIVED 0x20u

typedef struct lamsa_param {
    const char *name;     /* identifier: [A-Za-z_][A-Za-z0-9_]*         */
    const char *unit;     /* SI unit, e.g. "N", "m/s", "1/s", "" (none)  */
    double default_value; /* used when absent (ignored if REQUIRED)      */
    double min;           /* inclusive unless MIN_EXCLUSIVE; -inf: none  */
    double max;           /* inclusive unless MAX_EXCLUSIVE; +inf: none  */
    uint32_t flags;       /* LAMSA_PARAM_*                               */
    const char *doc;      /* one sentence                                */
} lamsa_param;

/* ------------------------------------------------------------------ */
/* Context handed to components at the end of loading (model.md §2, §6.1) */
/* ------------------------------------------------------------------ */

typedef struct lamsa_loaded_state {
    uint32_t struct_size;
    double y0;             /* loaded displacement, m (< 0)                  */
    double spring_force;   /* relaxed F_sp(y0), N                          */
    double latch_slope;    /* y_L'(0) of the latch                         */
    double mu;             /* latch–load kinetic friction coefficient      */
    double effective_mass; /* m_eff = m_load + m_spring/3, kg             */
    double latch_mass;     /* m_L, kg                                      */
    /* 1.2: the force with which an unlatching motor that declares
     * LAMSA_MOTOR_HOLDS_LATCH keeps the latch at rest at x = 0, N:
     * F_deact of model.md §6.1 (Coulomb) and §9.4 (the latch's friction
     * law; this is why the host computes it); ≥ 0 where friction alone
     * holds the latch.  NaN for other motors. */
    double holding_force;
} lamsa_loaded_state;

/* ------------------------------------------------------------------ */
/* Kind-specific function tables                                         */
/* ------------------------------------------------------------------ */

typedef struct lamsa_instance lamsa_instance; /* defined by each plugin */

typedef enum lamsa_kind {
    LAMSA_KIND_MOTOR = 1,
    LAMSA_KIND_SPRING = 2,
    LAMSA_KIND_LATCH = 3,
    LAMSA_KIND_LOAD = 4
} lamsa_kind;

/* A generalised force of a motor or spring.
 *   t     time, s: since the start of unlatching (LaMSA) or the motor's
 *         activation (direct actuation); t = +INFINITY asks for the
 *         long-time, relaxed state used by quasi-static loading, and then
 *         `state` is NULL.
 *   q, qdot  the component's own coordinate and its rate: a motor's
 *         contraction x_m (m) and ẋ_m; a spring's y (m, ≤ 0 when loaded)
 *         and ẏ.
 *   state the component's internal ODE states (NULL if it declares none).
 * Returns N: a motor's pull along +x_m; a spring's push towards y = 0. */
typedef double (*lamsa_force_fn)(const lamsa_instance *self, double t, double q, double qdot,
                                 const double *state);

#define LAMSA_ROLE_LOADING 0x1u    /* may load the spring / drive directly */
#define LAMSA_ROLE_UNLATCHING 0x2u /* may pull the latch                   */

/* The motor holds a latch steeper than friction allows (a deactivating
 * motor): exempt from the μ ≥ y_L'(0) loading test and the t = 0 stuck test
 * (model.md §2, §3). */
#define LAMSA_MOTOR_HOLDS_LATCH 0x1u

typedef struct lamsa_motor_api {
    uint32_t struct_size;
    uint32_t roles;                              /* LAMSA_ROLE_* bits                       */
    uint32_t flags;                              /* LAMSA_MOTOR_* bits                      */
    lamsa_force_fn force;                        /* F(t, x_m, ẋ_m, state), N                */
    double (*range)(const lamsa_instance *self); /* max contraction, m (may
                                                    be +inf)                */
} lamsa_motor_api;

typedef struct lamsa_spring_api {
    uint32_t struct_size;
    lamsa_force_fn force;                        /* F_sp(t, y, ẏ, state), N                 */
    double (*mass)(const lamsa_instance *self);  /* kg                      */
    double (*range)(const lamsa_instance *self); /* largest |y| it can be
                                                    loaded to, m (may be inf)*/
} lamsa_spring_api;

/* Shape of the latch surface at latch coordinate x (model.md §6.3). */
typedef struct lamsa_latch_geometry {
    double height;    /* y_L(x), m                 */
    double slope;     /* y_L'(x)                   */
    double curvature; /* y_L''(x), 1/m             */
} lamsa_latch_geometry;

typedef struct lamsa_latch_properties {
    uint32_t struct_size;
    double mass;              /* m_L, kg                                    */
    double mu;                /* kinetic friction coefficient               */
    double v0;                /* initial latch velocity, m/s                */
    double min_latching_dist; /* m                                          */
    double max_latching_dist; /* m (may be +inf)                            */
    double max_width;         /* x at which the load slides off the edge, m */
} lamsa_latch_properties;

/* Since 1.2: which branch of a friction law (model.md §9). */
#define LAMSA_FRICTION_STATIC 0u  /* φ_s: the most the contact holds at rest */
#define LAMSA_FRICTION_KINETIC 1u /* φ_k: the friction while the latch slides */

/* Since 1.2: a friction law's value at one normal force (model.md §9). */
typedef struct lamsa_friction {
    double force; /* φ(F_N), N: ≥ 0, φ(0) = 0                            */
    double slope; /* dφ/dF_N: ≥ 0; may be +INFINITY, only at F_N = 0      */
} lamsa_friction;

typedef struct lamsa_latch_api {
    uint32_t struct_size;
    /* Fill *g at x; return 0, or non-zero if x is outside the surface. */
    int (*geometry)(const lamsa_instance *self, double x, lamsa_latch_geometry *g);
    /* Fill *p (the host sets p->struct_size first; fill what fits). */
    void (*properties)(const lamsa_instance *self, lamsa_latch_properties *p);
    /* Optional (NULL if absent): the x at which y_L(x) - y_L(0) = rise, on
     * the rising part of the surface; lets the host integrate in the load's
     * coordinate where the surface is steep (near a vertical edge). */
    double (*position_at_rise)(const lamsa_instance *self, double rise);
    /* Since 1.2, optional (NULL or absent: Coulomb, φ_s = φ_k = mu F_N with
     * the properties' mu): the friction law at the contact (model.md §9).
     * Fill *f with φ and dφ/dF_N of branch `which` (LAMSA_FRICTION_*) at
     * normal force F_N ≥ 0; return 0, or non-zero where the law is
     * undefined.  Each branch continuous and non-decreasing, φ(0) = 0,
     * 0 ≤ φ_k ≤ φ_s.  A latch with a law ignores its mu. */
    int (*friction)(const lamsa_instance *self, uint32_t which, double normal_force,
                    lamsa_friction *f);
} lamsa_latch_api;

/* End-mass kinematics of a load (model.md §6.4, §7). */
typedef struct lamsa_end_kinematics {
    double displacement; /* m   */
    double velocity;     /* m/s */
    double acceleration; /* m/s² */
} lamsa_end_kinematics;

typedef struct lamsa_load_api {
    uint32_t struct_size;
    /* m_load at spring coordinate y, kg (constant for a point mass). */
    double (*effective_mass)(const lamsa_instance *self, double y);
    /* Effective mechanical advantage (reporting, model.md §7). */
    double (*ema)(const lamsa_instance *self);
    /* Optional (NULL: 0): velocity-dependent generalised force the lever
     * geometry adds along y, N (Appendix C's centripetal term). */
    double (*geometric_force)(const lamsa_instance *self, double y, double ydot);
    /* Optional (NULL: divide by EMA): kinematics at the end mass. */
    void (*end_kinematics)(const lamsa_instance *self, double y, double ydot, double yddot,
                           lamsa_end_kinematics *out);
    /* Optional (NULL: ½ m_load ẏ²): kinetic energy of load and lever, J. */
    double (*kinetic_energy)(const lamsa_instance *self, double y, double ydot);
    /* Since 1.1, optional (NULL or absent: +inf): the largest |y| the load's
     * geometry allows when loaded, m; it bounds the loading search (model.md
     * §2) as the spring's and motor's ranges do. */
    double (*range)(const lamsa_instance *self);
} lamsa_load_api;

/* ------------------------------------------------------------------ */
/* The component descriptor                                              */
/* ------------------------------------------------------------------ */

typedef struct lamsa_component {
    uint32_t abi_major;   /* LAMSA_ABI_MAJOR at build time             */
    uint32_t abi_minor;   /* LAMSA_ABI_MINOR at build time             */
    uint32_t struct_size; /* sizeof(lamsa_component) at build time     */
    uint32_t kind;        /* lamsa_kind                                */
    const char *name;     /* unique component name, an identifier      */
    const char *version;  /* the component's own version, "1.0.0"      */
    const char *summary;  /* one line                                  */
    const char *citation; /* where its equations come from             */

    const lamsa_param *params; /* static table of param_count entries    */
    uint32_t param_count;
    uint32_t param_size; /* sizeof(lamsa_param) at build time      */

    /* Mandatory.  values[i] is the value of params[i] (checked by the host
     * against min/max/flags; NaN for an absent DERIVED parameter). */
    lamsa_instance *(*create)(const lamsa_host *host, const double *values);
    void (*destroy)(lamsa_instance *self);

    /* Optional: receive the loaded system at the end of loading (model.md
     * §6.1).  Returns OK, LATCH_STUCK (a physical result), or ERROR after
     * host->error. */
    lamsa_status (*prepare)(lamsa_instance *self, const lamsa_loaded_state *loaded);

    /* Optional internal ODE states (model.md §6.2), integrated by the host with
     * the mechanical state.  state_count NULL means none.  Only springs and
     * motors may declare them: the host refuses a latch or load with a
     * state_count. */
    uint32_t (*state_count)(const lamsa_instance *self);
    /* Initial states: `loaded` at the start of unlatching, NULL at the
     * start of direct actuation (from rest at q = 0). */
    void (*state_initial)(const lamsa_instance *self, const lamsa_loaded_state *loaded,
                          double *state);
    /* d(state)/dt at (t, q, qdot, state). */
    void (*state_derivative)(const lamsa_instance *self, double t, double q, double qdot,
                             const double *state, double *rate);

    /* Optional: times t > 0 (same clock as force) where the component's
     * force is not smooth in t, e.g. the end of an activation ramp.  Writes
     * at most `capacity` times in increasing order; returns how many it has.
     * More than `capacity` (16) is an error the host reports naming the
     * component.  The integrator stops at each and metrics consider each
     * (model.md §7). */
    uint32_t (*breakpoints)(const lamsa_instance *self, double *times, uint32_t capacity);

    /* Exactly the table of this descriptor's kind is non-NULL. */
    const lamsa_motor_api *motor;
    const lamsa_spring_api *spring;
    const lamsa_latch_api *latch;
    const lamsa_load_api *load;
    /* Fields appended by later minor versions go here. */
} lamsa_component;

/* The entry point: returns descriptor number `index`, or NULL past the
 * last. */
typedef const lamsa_component *(*lamsa_plugin_entry_fn)(uint32_t index);

/* Every plugin defines this, exported (prototype for -Wmissing-prototypes):
 *   LAMSA_EXPORT const lamsa_component *LAMSA_PLUGIN_ENTRY(uint32_t index)
 *   { return index == 0 ? &my_component : NULL; }                        */
LAMSA_EXPORT const lamsa_component *LAMSA_PLUGIN_ENTRY(uint32_t index);

/* ------------------------------------------------------------------ */
/* Conveniences for writing a descriptor (optional)                      */
/* ------------------------------------------------------------------ */

/* The versioned head of a descriptor initialiser:
 *   static const lamsa_component c = { LAMSA_COMPONENT_HEAD, .kind = ... }; */
#define LAMSA_COMPONENT_HEAD                                                                       \
    .abi_major = LAMSA_ABI_MAJOR, .abi_minor = LAMSA_ABI_MINOR,                                    \
    .struct_size = sizeof(lamsa_component)

/* The parameter fields of a descriptor from a static array. */
#define LAMSA_PARAM_TABLE(table)                                                                   \
    .params = (table), .param_count = (uint32_t)(sizeof(table) / sizeof((table)[0])),              \
    .param_size = sizeof(lamsa_param)

/* The entry point of a plugin file with one component. */
#define LAMSA_PLUGIN_SINGLE(component)                                                             \
    LAMSA_EXPORT const lamsa_component *LAMSA_PLUGIN_ENTRY(uint32_t index)                         \
    {                                                                                              \
        return index == 0 ? &(component) : NULL;                                                   \
    }

#ifdef __cplusplus
}
#endif

#endif /* LAMSA_PLUGIN_H */
