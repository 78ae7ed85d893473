/* units.h — a value written with a unit ("10 g", "0.2 mm", "20 degC"),
 * converted to a parameter's SI unit through UDUNITS-2's unit database.
 *
 * One unit system serves the process: read from UDUNITS-2's default
 * database (ut_read_xml(NULL); the UDUNITS2_XML_PATH environment variable
 * names another) the first time a unit is converted, never for a file of
 * bare numbers, and freed when the program ends.  UDUNITS-2's parser keeps
 * global state, so every call into it is made under one lock: loads may run
 * in several threads at once. */
#ifndef LSA_MODEL_UNITS_H
#define LSA_MODEL_UNITS_H

/* The unit of a free sweep variable: any unit, its value converted to the
 * SI unit of the written unit's dimension (expressions compute in SI).
 * Compared by address: a lamsa_param whose unit is lsa_unit_any. */
extern const char lsa_unit_any[];

typedef enum lsa_unit_status {
    LSA_UNIT_OK,
    LSA_UNIT_UNKNOWN,  /* the written unit is not one UDUNITS-2 knows      */
    LSA_UNIT_SCALED,   /* it starts with a number ("2 g") or has an offset
                          ("kg @ 5"): not a plain unit                    */
    LSA_UNIT_MISMATCH, /* it is not of the target unit's dimension          */
    LSA_UNIT_NO_SYSTEM /* the unit database cannot be read (or no memory)   */
} lsa_unit_status;

/* Converts `value`, in the unit spelt `unit` (UTF-8, UDUNITS-2 syntax:
 * "g", "mm", "m/s", "N s/m", "kg/m^3", "degC", "%"), to the unit spelt
 * `to`: "" is dimensionless, lsa_unit_any the SI unit of `unit`'s
 * dimension.  A target unit the database does not know is reported as a
 * mismatch (no written unit converts to it).  A written unit starts with a
 * number only as the 1 of "1/s", and has no offset of its own ("@"): "10
 * 2 g" and "1 kg @ 5" are refused, not read as 20 g and 6 kg. */
lsa_unit_status lsa_unit_convert(double value, const char *unit, const char *to, double *out);

#endif
