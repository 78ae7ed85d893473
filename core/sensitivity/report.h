/* report.h — writing a sensitivity analysis (sensitivity.h): the readable
 * table and the JSON object of `lamsa sensitivity` (docs/cli.md). */
#ifndef LSA_SENSITIVITY_REPORT_H
#define LSA_SENSITIVITY_REPORT_H

#include <stdio.h>

#include "model/model.h"
#include "sensitivity/sensitivity.h"

/* One block per system and metric: the base value, then the parameters
 * ranked by |elasticity| (those with no effect at all on one line), the
 * unavailable ones with their reasons; then one-sided differences and
 * skipped parameters with theirs. */
void lsa_sensitivity_write_table(FILE *f, const lsa_model *model, const lsa_sensitivity *s);

/* Exactly one JSON object and a newline:
 * {"model", "step", "rtol", "integrator" (solver.method), "base":
 * {"lamsa": {"status", "metrics"[,
 * "message"]}, "direct": ...}, "parameters": [{"parameter", "value",
 * "method"[, "note"]}], "elasticities": {"lamsa": {METRIC: [{"parameter",
 * "elasticity", "method"} or {"parameter", "elasticity": null, "reason"},
 * ... ranked]}, "direct": ...}, "skipped": [{"parameter", "reason"}]}. */
void lsa_sensitivity_write_json(FILE *f, const lsa_model *model, const lsa_sensitivity *s);

#endif
