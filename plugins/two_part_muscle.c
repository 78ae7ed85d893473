/*
 * two_part_muscle — a muscle of two parts in parallel (model.md §6.1; Günther
 * et al. 2007, Haeufle et al. 2014): a contractile element (CE, Hill's
 * hyperbola scaled by activation and an isometric force-length curve, with
 * an eccentric branch) and a parallel elastic element (PEE):
 *
 *   F = max(F_CE, 0) + max(F_PE, 0),   l_CE = L_initial - x,  v_CE = -ẋ.
 *
 * Unlike hill_muscle the force has no length window: the range
 * L_initial - 0.7 l_CEopt only bounds the loading search.
 */
#include <lamsa/sdk/activation.h>
#include <lamsa/sdk/instance.h>

#include <lamsa/plugin.h>
#include <math.h>

/* Fixed shape constants of the model (model.md §6.1; Haeufle et al. 2014). */
#define NU_DESCENDING 1.5 /* force-length exponent, l_CE ≥ l_CEopt     */
#define NU_ASCENDING 3.0  /* force-length exponent, l_CE < l_CEopt      */
#define A_REL0 0.25       /* Hill's a/F_max at full activation          */
#define B_REL0 2.25       /* Hill's b/l_CEopt, 1/s                      */
#define S_ECC 2.0         /* eccentric/concentric slope ratio at v = 0  */
#define F_ECC 1.5         /* eccentric force asymptote, in q F_isom     */
#define NU_PEE 2.5        /* parallel element exponent                  */
#define F_PEE 2.0         /* PEE force at l_CE = (1 + dW_des) l_CEopt   */
#define Q_MIN 0.001       /* floor of the activation q                  */

struct lamsa_instance {
    double f_max;     /* N                                     */
    double l_opt;     /* l_CEopt, m                            */
    double l_pee0;    /* PEE rest length L_PEE0 l_CEopt, m     */
    double l_initial; /* CE length at zero contraction, m      */
    double r_act;     /* 1/s, may be +inf                      */
    double dw_des;    /* force-length width, descending limb   */
    double dw_asc;    /* force-length width, ascending limb    */
    double k_pee;     /* PEE stiffness, N/m^2.5                */
};

enum { P_F_MAX, P_L_CEOPT, P_L_PEE0, P_L_INITIAL, P_R_ACT, P_DW_DES, P_DW_ASC, P_COUNT };

static const lamsa_param params[P_COUNT] = {
    {"F_max", "N", NAN, 0.0, INFINITY, LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,
     "Maximum isometric force of the contractile element."},
    {"l_CEopt", "m", NAN, 0.0, INFINITY, LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,
     "Optimal length of the contractile element."},
    {"L_PEE0", "", 0.9, 0.0, INFINITY, LAMSA_PARAM_MIN_EXCLUSIVE,
     "Rest length of the parallel elastic element, in units of l_CEopt."},
    {"L_initial", "m", NAN, 0.0, INFINITY, LAMSA_PARAM_REQUIRED | LAMSA_PARAM_MIN_EXCLUSIVE,
     "Length of the contractile element at zero contraction."},
    {"r_act", "1/s", 200.0, 0.0, INFINITY, LAMSA_PARAM_MIN_EXCLUSIVE | LAMSA_PARAM_INF_OK,
     "Activation rate: full activation at t = 1/r_act (.inf: instantaneous)."},
    {"dW_des", "", 0.15, 0.0, INFINITY, LAMSA_PARAM_MIN_EXCLUSIVE,
     "Width of the force-length curve above l_CEopt (descending limb)."},
    {"dW_asc", "", 0.15, 0.0, INFINITY, LAMSA_PARAM_MIN_EXCLUSIVE,
     "Width of the force-length curve below l_CEopt (ascending limb)."},
};

/* K_PEE = F_PEE F_max / (l_CEopt (dW_des + 1 - L_PEE0))^ν_PEE
 * (model.md §6.1; Haeufle et al. 2014). */
static double pee_stiffness(double f_max, double l_opt, double dw_des, double l_pee0_rel)
{
    return F_PEE * f_max / pow(l_opt * (dw_des + 1.0 - l_pee0_rel), NU_PEE);
}

static lamsa_instance *create(const lamsa_host *host, const double *values)
{
    /* K_PEE needs the PEE's rest length below the length where it pulls
     * F_PEE F_max, (1 + dW_des) l_CEopt (model.md §6.1). */
    if (!(values[P_L_PEE0] < 1.0 + values[P_DW_DES])) {
        host->error(host->context, "L_PEE0",
                    "L_PEE0 (%g) must be below 1 + dW_des (%g): the parallel "
                    "element's stiffness is undefined otherwise",
                    values[P_L_PEE0], 1.0 + values[P_DW_DES]);
        return NULL;
    }
    lamsa_instance muscle = {
        .f_max = values[P_F_MAX],
        .l_opt = values[P_L_CEOPT],
        .l_pee0 = values[P_L_PEE0] * values[P_L_CEOPT],
        .l_initial = values[P_L_INITIAL],
        .r_act = values[P_R_ACT],
        .dw_des = values[P_DW_DES],
        .dw_asc = values[P_DW_ASC],
        .k_pee =
            pee_stiffness(values[P_F_MAX], values[P_L_CEOPT], values[P_DW_DES], values[P_L_PEE0]),
    };
    return lamsa_instance_copy(host, &muscle, sizeof muscle);
}

/* q = max(min(r_act t, 1), Q_MIN): the floor keeps q continuous at t = 0;
 * 1 at t = ∞ (relaxed) or for r_act = ∞ (model.md §6.1).  NaN stays NaN. */
static double activation(const lamsa_instance *m, double t)
{
    double q = lamsa_activation_ramp(m->r_act, t);
    return isnan(q) ? q : fmax(q, Q_MIN);
}

/* F_isom = exp(-|(l_CE/l_CEopt - 1)/dW|^ν): dW_des, ν = 1.5 for
 * l_CE ≥ l_CEopt, dW_asc, ν = 3 below (model.md §6.1; Haeufle et al. 2014). */
static double isometric_force(const lamsa_instance *m, double l_ce)
{
    double strain = l_ce / m->l_opt - 1.0;
    if (l_ce >= m->l_opt) return exp(-pow(fabs(strain / m->dw_des), NU_DESCENDING));
    return exp(-pow(fabs(strain / m->dw_asc), NU_ASCENDING));
}

/* Hill's constants, relative, for a shortening CE (model.md §6.1):
 * A_rel = 0.25 (1 + 3q)/4 · (F_isom if l_CE ≥ l_CEopt, else 1),
 * B_rel = 2.25 (3 + 4q)/7. */
typedef struct hill_constants {
    double a_rel; /* force constant, in F_max */
    double b_rel; /* velocity constant, 1/s   */
} hill_constants;

static hill_constants concentric_constants(const lamsa_instance *m, double q, double l_ce,
                                           double f_isom)
{
    double length_factor = l_ce >= m->l_opt ? f_isom : 1.0;
    return (hill_constants){
        .a_rel = A_REL0 * (1.0 + 3.0 * q) / 4.0 * length_factor,
        .b_rel = B_REL0 * (3.0 + 4.0 * q) / 7.0,
    };
}

/* Lengthening CE (model.md §6.1; Haeufle et al. 2014): A_rel = -F_ecc q F_isom,
 * B_rel = q F_isom (1 - F_ecc)/(q F_isom + A_rel,conc) · B_rel,conc/S_ecc,
 * the slope at v_CE = 0 being S_ecc times the concentric one. */
static hill_constants eccentric_constants(hill_constants conc, double q_isom)
{
    return (hill_constants){
        .a_rel = -F_ECC * q_isom,
        .b_rel = q_isom * (1.0 - F_ECC) / (q_isom + conc.a_rel) * conc.b_rel / S_ECC,
    };
}

/* F_CE = F_max [(q F_isom + A_rel)/(1 - v_CE/(l_CEopt B_rel)) - A_rel]
 * (model.md §6.1; Günther et al. 2007), evaluated in the equivalent form
 * F_max (q F_isom l_CEopt B_rel + A_rel v_CE)/(l_CEopt B_rel - v_CE): the
 * first form loses q F_isom against A_rel when activation is tiny (at the
 * start of the ramp, q = r_act t), and would report a zero force there. */
static double contractile_force(const lamsa_instance *m, double q, double l_ce, double v_ce)
{
    double f_isom = isometric_force(m, l_ce), q_isom = q * f_isom;
    hill_constants c = concentric_constants(m, q, l_ce, f_isom);
    if (v_ce > 0.0) c = eccentric_constants(c, q_isom);
    double lb = m->l_opt * c.b_rel; /* velocity scale, m/s (< 0 eccentric) */
    return m->f_max * (q_isom * lb + c.a_rel * v_ce) / (lb - v_ce);
}

/* F_PE = K_PEE (l_CE - L_PEE0 l_CEopt)^2.5 when stretched beyond its rest
 * length, else 0 (model.md §6.1; Haeufle et al. 2014). */
static double parallel_force(const lamsa_instance *m, double l_ce)
{
    double stretch = l_ce - m->l_pee0;
    return stretch >= 0.0 ? m->k_pee * pow(stretch, NU_PEE) : 0.0;
}

static double muscle_force(const lamsa_instance *self, double t, double x, double xdot,
                           const double *state)
{
    (void)state;
    if (!isfinite(x) || !isfinite(xdot) || isnan(t) || t == -INFINITY) return NAN;
    double l_ce = self->l_initial - x; /* model.md §6.1 [fix]: not l_CEopt - x */
    double v_ce = -xdot;               /* contraction shortens the CE */
    double q = activation(self, t);
    /* F = max(F_CE, 0) + max(F_PE, 0) (model.md §6.1) */
    return fmax(contractile_force(self, q, l_ce, v_ce), 0.0) +
           fmax(parallel_force(self, l_ce), 0.0);
}

/* The loading search bound L_initial - 0.7 l_CEopt (model.md §6.1, §2); may be
 * ≤ 0, which the host reports as loading_failed. */
static double muscle_range(const lamsa_instance *self)
{
    return self->l_initial - 0.7 * self->l_opt;
}

/* Where q is not smooth (model.md §7): it leaves its floor at t = Q_MIN/r_act
 * and the ramp ends at t = 1/r_act. */
static uint32_t breakpoints(const lamsa_instance *self, double *times, uint32_t capacity)
{
    if (isinf(self->r_act)) return 0;
    const double at[2] = {Q_MIN / self->r_act, 1.0 / self->r_act};
    for (uint32_t i = 0; i < 2 && i < capacity; i++) times[i] = at[i];
    return 2;
}

static const lamsa_motor_api motor_api = {
    .struct_size = sizeof(lamsa_motor_api),
    .roles = LAMSA_ROLE_LOADING | LAMSA_ROLE_UNLATCHING,
    .flags = 0u,
    .force = muscle_force,
    .range = muscle_range,
};

static const lamsa_component descriptor = {
    LAMSA_COMPONENT_HEAD,
    .kind = LAMSA_KIND_MOTOR,
    .name = "two_part_muscle",
    .version = "1.0.0",
    .summary = "Muscle: contractile element with eccentric branch, parallel "
               "elastic element",
    .citation = "Guenther et al. 2007; Haeufle et al. 2014; Cook et al. 2022 "
                "Integr. Org. Biol. 4:obac032",
    LAMSA_PARAM_TABLE(params),
    .create = create,
    .destroy = lamsa_instance_free,
    .breakpoints = breakpoints,
    .motor = &motor_api,
};

LAMSA_PLUGIN_SINGLE(descriptor)
