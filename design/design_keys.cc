#include "design/design_keys.h"

namespace mvdc::design::design_keys {

const KeySection& top_level() {
  static const KeySection s{
      "",
      "The top level of a design spec (`mvdc design`).",
      {
          text_param("description", "free text"),
          required(text_param("scenario", "the scenario file to design for, relative to the spec's folder")),
          with_default_text(text_param("case", "the case designed for; required when the scenario has several"),
                            "the only case"),
          custom_param("set", "mapping", "",
                       "PATH: value overrides of the scenario, applied as `--set PATH=VALUE` (after the case's own, "
                       "before the parameters and conditions)"),
          required(custom_param("parameters", "mapping", "",
                                "name -> free parameter (below); the grid is their product, the last one varying "
                                "fastest, at most 100000 points")),
          custom_param("conditions", "mapping", "",
                       "name -> uncertain condition (below), drawn for every Monte Carlo sample"),
          required(custom_param("requirements", "list of mappings", "",
                                "conditions that must hold with a given probability (below)")),
          required(custom_param("objective", "mapping", "", "what the chosen point minimises or maximises (below)")),
          custom_param("certify", "mapping", "", "when the Monte Carlo certification stops (below)"),
          custom_param("compare", "mapping", "", "the comparison of the design with the baseline (below)"),
          custom_param("baseline", "mapping", "",
                       "parameter name -> value for every parameter: a point to compare the design with (a value "
                       "of a choice list must be one of its choices)"),
      }};
  return s;
}

const KeySection& parameter() {
  static const KeySection s{
      "parameters.NAME",
      "A free parameter: one axis of the design grid. Requirements and the objective read its value by NAME, which "
      "must not be a metric's, an analysis value's or a condition's name. Give `path` or `paths`, and `range` or "
      "`choices`.",
      {
          text_param("path", "the scenario key path the value is written into, as for --set"),
          custom_param("paths", "list of key paths", "", "or several paths, each set to the same value"),
          custom_param("range", "list of 2 numbers", "", "[low, high], low < high: the grid's ends"),
          custom_param("choices", "list of YAML values", "", "or the values themselves, in order (not empty)"),
          with_default(choice_param("scale", {"linear", "log", "integer"},
                                    "linear: equal steps; log: equal ratios (low > 0); integer: the linear grid "
                                    "rounded, repeats dropped (integer ends)"),
                       std::string("linear")),
          with_default_text(integer_param("levels", "grid values over the range, ends included, at least 2"),
                            "integer scale: every integer of the range; else required"),
      }};
  return s;
}

const KeySection& condition() {
  static const KeySection s{
      "conditions.NAME",
      "An uncertain condition: drawn for every Monte Carlo sample, at its nominal for the screening and the "
      "nominal run. Requirements read the drawn value by NAME.",
      {
          required(text_param("path", "the scenario key path the value is written into, as for --set")),
          required(text_param("dist",
                              "the distribution in the --dist language, e.g. `uniform(0.005, 0.03)`, "
                              "`loguniform(1e4, 1e5)`, `normal(0, 0.1, min=-0.2)`, `choice(a, b)`")),
          with_default_text(custom_param("nominal", "YAML value", "", "the value at screening and the nominal run"),
                            "the scenario's own value at path"),
      }};
  return s;
}

const KeySection& requirement() {
  static const KeySection s{
      "requirements[i]",
      "A condition in the `expect:` language (docs/testing.md) over the summary metrics, the analysis values, the "
      "trace in windows and the parameters' and conditions' names, with the probability it must hold with: the "
      "Wilson 95 % lower bound of its pass rate must reach it.",
      {
          required(custom_param("condition", "condition", "", "e.g. `delay_margin_s > 1.2 * dead_time`")),
          required(number_param("probability", "", "the required pass rate, 0 < p < 1 (below 0.5 warns)")),
          with_default_text(text_param("name", "the requirement's name in the report"), "the condition's text"),
      }};
  return s;
}

const KeySection& objective() {
  static const KeySection s{
      "objective",
      "The value the chosen point optimises at the nominal conditions: give exactly one of `minimize` and "
      "`maximize`, an expression over the same names as a requirement.",
      {
          custom_param("minimize", "expression", "", "e.g. `settling_time`"),
          custom_param("maximize", "expression", "", "e.g. `delay_margin_s`"),
      }};
  return s;
}

const KeySection& certify() {
  static const KeySection s{
      "certify",
      "The Monte Carlo certification of a point: after every batch it is certified when every requirement's Wilson "
      "lower bound reaches its probability, rejected when some upper bound falls below it, undecided at "
      "max_samples.",
      {
          with_default(positive(integer_param("max_samples", "samples at most per point")), 400.0),
          with_default(positive(integer_param("batch", "samples between two checks, at most max_samples")), 16.0),
      }};
  return s;
}

const KeySection& compare() {
  static const KeySection s{
      "compare",
      "The design and the `baseline` run on the same samples.",
      {
          with_default(positive(integer_param("samples", "common samples of the comparison")), 100.0),
      }};
  return s;
}

std::vector<const KeySection*> all() {
  return {&top_level(), &parameter(), &condition(), &requirement(), &objective(), &certify(), &compare()};
}

ReferencePart reference_part() {
  return ReferencePart{"Design spec",
                       "A design spec (`mvdc design`) names the scenario, the free parameters and "
                       "their grid, the uncertain conditions, the requirements with their probabilities and the "
                       "objective. Unknown and duplicate keys are errors, and every error is reported at once.",
                       all()};
}

}  // namespace mvdc::design::design_keys
