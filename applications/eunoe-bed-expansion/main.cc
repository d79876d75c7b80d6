// eunoe-bed-expansion: expansion of a liquid-fluidized bed by Richardson-Zaki and by drag
// balances (thesis Chapter 5). The computation lives in libeunoe_closures.
//   eunoe-bed-expansion case.prm | --print-parameters | --help
//   eunoe-bed-expansion --diameter D --density RHO --mass M --flow-rates Q1,Q2 ...
#include <eunoe/closures/bed_expansion/bed_expansion.h>
#include <eunoe/closures/bed_expansion/bed_expansion_parameters.h>
#include <eunoe/core/application.h>

#include <iostream>
#include <string>

int main(int argc, char **argv)
{
  const std::string first = argc > 1 ? argv[1] : "";
  if (first == "--help" || first == "-h")
    std::cout << eunoe::closures::bed_expansion_options_help() << "\n";
  else if (first.rfind("--", 0) == 0 && first != "--print-parameters")
    return eunoe::closures::run_bed_expansion_command_line(argc, argv);

  eunoe::core::Application app;
  app.name = "eunoe-bed-expansion";
  app.description =
      "expansion of a liquid-fluidized bed: Richardson-Zaki and drag balances";
  app.declare_parameters = &eunoe::closures::BedExpansionParameters::declare_parameters;
  app.run = &eunoe::closures::run_bed_expansion;
  return eunoe::core::run_application(argc, argv, app);
}
