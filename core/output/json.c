/* json.c — the result object of `lamsa run --json` (strings: base/json_string.c). */
#include <math.h>

#include "output/output.h"

/* {"status": S, "metrics": {...}[, "message": M]} — only metrics that
 * exist for the status, and only finite numbers (JSON has no NaN/∞). */
void lsa_json_result(FILE *f, const lsa_result *r)
{
    fputs("{\"status\": ", f);
    lsa_json_string(f, lsa_status_name(r->status));
    fputs(", \"metrics\": {", f);
    const char *sep = "";
    for (int m = 0; m < LSA_METRIC_COUNT; m++) {
        if (!lsa_result_has(r, (lsa_metric)m) || !isfinite(r->value[m])) continue;
        fprintf(f, "%s\"%s\": %.17g", sep, lsa_metric_table[m].name, r->value[m]);
        sep = ", ";
    }
    fputc('}', f);
    const char *limit = lsa_loading_limit_name(r->loading_limit);
    if (limit) {
        fputs(", \"loading_limit\": ", f);
        lsa_json_string(f, limit);
    }
    if (r->status != LAMSA_STATUS_OK) {
        fputs(", \"message\": ", f);
        lsa_json_string(f, r->reason);
    }
    fputc('}', f);
}

void lsa_write_json(FILE *f, const lsa_model *model, const lsa_result *lamsa,
                    const lsa_result *direct)
{
    fputs("{\"model\": ", f);
    lsa_json_string(f, model->name);
    fputs(", \"lamsa\": ", f);
    lsa_json_result(f, lamsa);
    fputs(", \"direct\": ", f);
    lsa_json_result(f, direct);
    fputs(", \"provenance\": ", f);
    lsa_json_provenance(f, model, NULL);
    fputs("}\n", f);
}
