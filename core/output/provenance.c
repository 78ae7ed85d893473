/* provenance.c — what produced a result, for `lamsa run --json`,
 * metrics.json and a sweep's FILE.provenance.json (docs/cli.md,
 * "Provenance"): lamsa's version and ABI, the model file, the solver
 * settings, per role the plugin (name, version, ABI, file) with every
 * parameter value the run used, defaults included; what the caller adds
 * (a sweep's axes); and a fingerprint of all of it but the paths. */
#define _DEFAULT_SOURCE
#include <inttypes.h>
#include <math.h>
#include <stdlib.h>

#include "lamsa_config.h"
#include "output/output.h"

/* A parameter value: a number; null for an absent DERIVED value (the
 * plugin computed it); the strings "inf"/"-inf" (JSON has no ∞). */
void lsa_json_value(FILE *f, double v)
{
    if (isnan(v))
        fputs("null", f);
    else if (isinf(v))
        fputs(v > 0 ? "\"inf\"" : "\"-inf\"", f);
    else
        fprintf(f, "%.17g", v);
}

static void json_component(FILE *f, const lsa_model_component *c, int with_paths)
{
    fputs("{\"plugin\": ", f);
    lsa_json_string(f, c->desc->name);
    fputs(", \"version\": ", f);
    lsa_json_string(f, c->desc->version);
    fprintf(f, ", \"abi\": \"%u.%u\"", c->desc->abi_major, c->desc->abi_minor);
    if (with_paths) {
        fputs(", \"file\": ", f);
        lsa_json_string(f, c->plugin_path ? c->plugin_path : "");
    }
    fputs(", \"parameters\": {", f);
    for (uint32_t i = 0; i < c->desc->param_count; i++) {
        fputs(i ? ", " : "", f);
        lsa_json_string(f, lsa_param_at(c->desc, i)->name);
        fputs(": ", f);
        lsa_json_value(f, c->values[i]);
    }
    fputs("}}", f);
}

/* The solver settings and the components ("file" only with_paths). */
static void json_settings(FILE *f, const lsa_model *model, int with_paths)
{
    fprintf(f,
            "\"solver\": {\"method\": \"%s\", \"rtol\": %.17g, \"atol\": %.17g, "
            "\"max_steps\": %ld, \"max_evaluations\": %ld}",
            model->solver.method->name, model->solver.rtol, model->solver.atol,
            model->solver.max_steps, model->solver.max_evaluations);
    fputs(", \"components\": {", f);
    for (int r = 0; r < LSA_ROLE_COUNT; r++) {
        fputs(r ? ", " : "", f);
        lsa_json_string(f, lsa_role_name((lsa_role)r));
        fputs(": ", f);
        if (model->component[r].desc)
            json_component(f, &model->component[r], with_paths);
        else
            fputs("null", f);
    }
    fputc('}', f);
}

/* FNV-1a, 64 bits (Fowler, Noll, Vo): a fingerprint, not a defence. */
static uint64_t fnv1a(const char *s, size_t n)
{
    uint64_t h = 0xcbf29ce484222325u;
    for (size_t i = 0; i < n; i++) h = (h ^ (unsigned char)s[i]) * 0x100000001b3u;
    return h;
}

int lsa_provenance_fingerprint(const lsa_model *model, lsa_json_extra *extra, char out[17])
{
    char *text = NULL;
    size_t len = 0;
    FILE *mem = open_memstream(&text, &len);
    if (!mem) return -1;
    fprintf(mem, "lamsa %s abi %u.%u ", LAMSA_VERSION, LAMSA_ABI_MAJOR, LAMSA_ABI_MINOR);
    json_settings(mem, model, 0);
    if (extra) extra(mem, model);
    int rc = fclose(mem) == 0 ? 0 : -1;
    if (rc == 0) snprintf(out, 17, "%016" PRIx64, fnv1a(text, len));
    free(text);
    return rc;
}

void lsa_json_provenance(FILE *f, const lsa_model *model, lsa_json_extra *extra)
{
    char fingerprint[17];
    if (lsa_provenance_fingerprint(model, extra, fingerprint) != 0) fingerprint[0] = '\0';
    fprintf(f,
            "{\"lamsa\": \"%s\", \"abi\": \"%u.%u\", \"fingerprint\": \"%s\", "
            "\"model_file\": ",
            LAMSA_VERSION, LAMSA_ABI_MAJOR, LAMSA_ABI_MINOR, fingerprint);
    lsa_json_string(f, model->file ? model->file : "");
    fputs(", ", f);
    json_settings(f, model, 1);
    if (extra) extra(f, model);
    fputc('}', f);
}
