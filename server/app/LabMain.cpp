// feint-lab: the experiment lab's command line. Each subcommand is one function that adds
// itself to the app: check (data files), run, list and calibrate (the thesis' experiments),
// variant (a scene variant as a file).
#include "lab/CheckCommand.h"
#include "lab/RunCommand.h"
#include "lab/VariantCommand.h"

#include <CLI/CLI.hpp>

int main(int argc, char** argv) {
    CLI::App app{"feint-lab: check data files and run the thesis' experiments"};
    app.require_subcommand(1);
    feint::lab::addCheckCommand(app);
    feint::lab::addExperimentCommands(app);
    feint::lab::addVariantCommand(app);
    CLI11_PARSE(app, argc, argv);
    return 0;
}
