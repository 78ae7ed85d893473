/*
 * q10_muscle — a temperature-dependent Hill-type muscle, a lamsa plugin
 * built out of tree on the plugin SDK (README.md in this directory).
 *
 * The muscle is the Hill muscle of <lamsa/sdk/hill.h> (lamsa's docs/model.md §6.1;
 * Rosario et al. 2016; Cook et al. 2022, Appendix A, Table A1),
 *
 *   F = F_max · force_length(L) · force_velocity(ẋ) · activation(t),
 *
 * whose maximum isometric force F_max, maximum shortening velocity v_max
 * and activation rate r_act are those at a reference temperature T_ref,
 * each scaled to the muscle's temperature T with its own temperature
 * coefficient Q10 (the factor by which a rate changes per 10 K):
 *
 *   p(T) = p(T_ref) · Q10_p^((T - T_ref)/10 K)     p = F_max, v_max, r_act
 *
 * (the definition of Q10, Q10 = (p(T2)/p(T1))^(10 K/(T2 - T1)), solved for
 * p(T2); Bennett 1984, Am. J. Physiol. 247:R217-R229; James 2013,
 * J. Comp. Physiol. B 183:723-733).  Lengths and the force-length shape do
 * not depend on temperature here.  Isometric force depends little on
 * temperature (Q10 about 1-1.5), shortening velocity and the rates of force
 * development much more (about 1.5-3; Bennett 1984; James 2013): so the
 * spring a muscle loads slowly stores nearly the same energy warm or cold,
 * while a muscle that moves the load itself slows as it cools (Deban &
 * Richardson 2011, J. Exp. Zool. A 315:618-630; Anderson & Deban 2010,
 * PNAS 107:5495-5499).
 *
 * The plugin scales the three values once, in create; everything else is
 * the SDK's Hill muscle, unchanged.  Temperatures are in kelvin (SI):
 * T [K] = T [°C] + 273.15.
 */
#include <lamsa/sdk/hill.h>
#include <lamsa/sdk/instance.h>

#include <lamsa/plugin.h>

#include <math.h>

struct lamsa_instance {
    lamsa_hill_muscle muscle; /* first; F_max, v_max, r_act already at T */
};

/* The parameter table: the Hill muscle's eight rows (their F_max, v_max and
 * r_act are the values at T_ref), then the temperature model's. */
enum { P_T = LAMSA_HILL_PARAM_COUNT, P_T_REF, P_Q10_F_MAX, P_Q10_V_MAX, P_Q10_R_ACT, P_COUNT };

/* Temperatures: -10 °C to 50 °C (263.15 K to 323.15 K), the span of
 * ectotherm muscle experiments; a Q10 is an empirical fit over a limited
 * range and should not be extrapolated far.  Defaults: T = T_ref = 20 °C,
 * where the muscle is exactly lamsa's hill_muscle.  Q10 defaults are
 * representative values inside the published ranges (README.md). */
static const lamsa_param params[P_COUNT] = {
    LAMSA_HILL_PARAMS,
    {"T", "K", 293.15, 263.15, 323.15, 0u,
     "Muscle temperature (K = °C + 273.15; default 293.15 K = 20 °C)."},
    {"T_ref", "K", 293.15, 263.15, 323.15, 0u,
     "Temperature at which F_max, v_max and r_act are given "
     "(K = °C + 273.15; default 293.15 K = 20 °C)."},
    {"Q10_F_max", "", 1.2, 0.0, 10.0, LAMSA_PARAM_MIN_EXCLUSIVE,
     "Q10 of the maximum isometric force (muscle: about 1-1.5, "
     "Bennett 1984)."},
    {"Q10_v_max", "", 2.0, 0.0, 10.0, LAMSA_PARAM_MIN_EXCLUSIVE,
     "Q10 of the maximum shortening velocity (muscle: about 1.5-2.5, "
     "Bennett 1984)."},
    {"Q10_r_act", "", 2.5, 0.0, 10.0, LAMSA_PARAM_MIN_EXCLUSIVE,
     "Q10 of the activation rate (rates of force development: about 2-3, "
     "Bennett 1984)."},
};

/* Q10^((T - T_ref)/10 K): the factor a quantity with this Q10 changes by
 * from T_ref to T (Bennett 1984; James 2013).  Exactly 1 at T = T_ref. */
static double q10_factor(double q10, double t, double t_ref)
{
    return pow(q10, (t - t_ref) / 10.0);
}

static lamsa_instance *create(const lamsa_host *host, const double *values)
{
    lamsa_instance self;
    /* The Hill muscle at T_ref (model.md §6.1): the SDK reads its eight rows. */
    if (!lamsa_hill_from_values(host, values, &self.muscle)) return NULL;
    double t = values[P_T], t_ref = values[P_T_REF];
    /* p(T) = p(T_ref) · Q10_p^((T - T_ref)/10), for each of the three
     * (Bennett 1984; James 2013).  An infinite v_max or r_act stays
     * infinite: the factor is finite and positive. */
    self.muscle.f_max *= q10_factor(values[P_Q10_F_MAX], t, t_ref);
    self.muscle.v_max *= q10_factor(values[P_Q10_V_MAX], t, t_ref);
    self.muscle.r_act *= q10_factor(values[P_Q10_R_ACT], t, t_ref);
    if (!(self.muscle.f_max > 0.0 && self.muscle.f_max < INFINITY)) {
        host->error(host->context, "Q10_F_max",
                    "F_max scaled to T = %g K is %g N: not a finite positive "
                    "force",
                    t, self.muscle.f_max);
        return NULL;
    }
    if (!(self.muscle.v_max > 0.0) || !(self.muscle.r_act > 0.0)) {
        host->error(host->context, NULL,
                    "v_max (%g m/s) or r_act (%g 1/s) scaled to T = %g K is "
                    "not positive",
                    self.muscle.v_max, self.muscle.r_act, t);
        return NULL;
    }
    host->log(host->context, LAMSA_LOG_DEBUG, "at T = %g K: F_max %g N, v_max %g m/s, r_act %g 1/s",
              t, self.muscle.f_max, self.muscle.v_max, self.muscle.r_act);
    return lamsa_instance_copy(host, &self, sizeof self);
}

/* The motor's force, range and breakpoints are the SDK's Hill muscle's,
 * F_max · force_length · force_velocity · activation with the values at T
 * (model.md §6.1; Rosario et al. 2016), the range the short end of the
 * force-length window (a length: independent of temperature), the
 * breakpoint the end of the activation ramp at t = 1/r_act(T) (model.md §7):
 * the instance begins with its lamsa_hill_muscle, as <lamsa/sdk/hill.h>
 * asks. */
static const lamsa_motor_api motor_api = {
    .struct_size = sizeof(lamsa_motor_api),
    .roles = LAMSA_ROLE_LOADING | LAMSA_ROLE_UNLATCHING,
    .flags = 0u,
    .force = lamsa_hill_motor_force,
    .range = lamsa_hill_motor_range,
};

static const lamsa_component descriptor = {
    LAMSA_COMPONENT_HEAD,
    .kind = LAMSA_KIND_MOTOR,
    .name = "q10_muscle",
    .version = "1.0.0",
    .summary = "Hill-type muscle whose F_max, v_max and r_act scale with "
               "temperature by their Q10s",
    .citation = "Hill muscle: Rosario et al. 2016; Cook et al. 2022 Integr. "
                "Org. Biol. 4:obac032, Appendix A.  Q10 scaling: Bennett 1984 "
                "Am. J. Physiol. 247:R217; James 2013 J. Comp. Physiol. B "
                "183:723",
    LAMSA_PARAM_TABLE(params),
    .create = create,
    .destroy = lamsa_instance_free,
    .breakpoints = lamsa_hill_motor_breakpoints,
    .motor = &motor_api,
};

LAMSA_PLUGIN_SINGLE(descriptor)
