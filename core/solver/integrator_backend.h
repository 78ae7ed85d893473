/* integrator_backend.h — the backends' type tables, for the table of all
 * of them (integrator.c); the phases see them as lsa_integrator_arkode and
 * lsa_integrator_dopri5 (integrator.h). */
#ifndef LSA_INTEGRATOR_BACKEND_H
#define LSA_INTEGRATOR_BACKEND_H

#include "solver/integrator.h"

extern const lsa_integrator_type lsa_integrator_arkode_type; /* integrator_arkode.c */
extern const lsa_integrator_type lsa_integrator_dopri5_type; /* integrator_dopri5.c */

#endif
