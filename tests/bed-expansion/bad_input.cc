// Bad input gets a clear message naming the key and what is allowed, not a number:
// a negative diameter, a particle lighter than the liquid, a flow rate at which the bed
// washes out (above the terminal velocity), both through a parameter text and through
// the command-line options; and a good input gives one CSV row per flow rate with the
// columns the plot script reads.
#include <eunoe/closures/bed_expansion/bed_expansion.h>
#include <eunoe/closures/bed_expansion/bed_expansion_parameters.h>
#include <eunoe/core/input_error.h>
#include <eunoe/core/parameter_file.h>

#include "../closures/check.h"

#include <sstream>
#include <string>

using eunoe_test::check_true;

namespace
{
std::string particle(const std::string &d, const std::string &rho, const std::string &q)
{
  return "subsection lagrangian physical properties\n  subsection particle type 0\n"
         "    set diameter = " +
         d + "\n    set density particles = " + rho +
         "\n    set bed mass = 2\n    set flow rates = " + q + "\n  end\nend\n";
}

// Parses and computes; returns the InputError's message, or "" if none was thrown.
std::string error_of(const std::string &text,
                     eunoe::closures::BedExpansionResult *out = nullptr,
                     eunoe::closures::BedExpansionParameters *par_out = nullptr)
{
  using namespace eunoe::closures;
  try
  {
    dealii::ParameterHandler prm;
    BedExpansionParameters::declare_parameters(prm);
    eunoe::core::parse_parameter_string(prm, text, "case.prm");
    BedExpansionParameters par;
    par.parse_parameters(prm, "case.prm");
    const auto r = compute_bed_expansion(par, "case.prm");
    if (out)
      *out = r;
    if (par_out)
      *par_out = par;
  }
  catch (const eunoe::core::InputError &e)
  {
    std::printf("     message: %s\n", e.what());
    return e.what();
  }
  return "";
}

bool has(const std::string &s, const std::string &part)
{
  return s.find(part) != std::string::npos;
}
} // namespace

int main()
{
  using namespace eunoe::closures;
  std::string m = error_of(particle("-0.003", "2500", "10"));
  check_true("negative diameter: names file, key and 'must be positive'",
             has(m, "case.prm") && has(m, "particle type 0/diameter") &&
                 has(m, "positive") && has(m, "allowed"));
  m = error_of(particle("0.003", "900", "10"));
  check_true(
      "particle lighter than water: names 'density particles' and the liquid density",
      has(m, "density particles") && has(m, "995.8") && has(m, "floats"));
  // 3.09 mm alumina, no measured U_0: Dalla Valle predicts 0.434 m/s = 204 L/min here.
  m = error_of(particle("0.00309", "3586", "40, 250"));
  check_true("flow rate above the terminal velocity: names 'flow rates' and washes out",
             has(m, "flow rates") && has(m, "washes out") && has(m, "terminal velocity"));

  // Command-line form: the same checks, the option named.
  try
  {
    command_line_to_parameters({"--diameter", "1e-3", "--density", "3000", "--mass", "1",
                                "--flow-rates", "1", "--colour", "red"});
    check_true("unknown option refused", false);
  }
  catch (const eunoe::core::InputError &e)
  {
    std::printf("     message: %s\n", e.what());
    check_true("unknown option refused with its name", has(e.what(), "--colour"));
  }
  m = error_of(command_line_to_parameters(
      {"--diameter=-2e-3", "--density", "3000", "--mass", "1", "--flow-rates", "1,2"}));
  check_true("command line: negative diameter refused",
             has(m, "diameter") && has(m, "positive"));

  // A good case: 2 flow rates -> 2 rows, the CSV has the required columns.
  BedExpansionResult r;
  BedExpansionParameters par;
  m = error_of(particle("0.00309", "3586", "40, 75"), &r, &par);
  check_true("good input accepted", m.empty() && r.rows.size() == 2);
  std::ostringstream csv;
  write_bed_expansion_csv(csv, par, r);
  const std::string header = csv.str().substr(0, csv.str().find('\n'));
  bool all = true;
  for (const char *c : {"particle", "Q_L_min", "U_m_s", "eps_rz", "eps_rz_k1", "eps_rong",
                        "eps_difelice", "eps_beetstra", "dp_Pa"})
    all = all && has("," + header + ",", std::string(",") + c + ",");
  check_true("CSV header has particle, Q_L_min, U_m_s, eps_rz, eps_rz_k1, eps_rong, "
             "eps_difelice, eps_beetstra, dp_Pa",
             all);
  int lines = 0;
  for (const char ch : csv.str())
    lines += ch == '\n';
  check_true("CSV has a header and one row per flow rate (" + std::to_string(lines) +
                 " lines)",
             lines == 3);
  std::printf("%d failure(s)\n", eunoe_test::failures);
  return eunoe_test::failures;
}
