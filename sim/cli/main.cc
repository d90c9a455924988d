// mvdc: validate, list and (with the simulator) run controller graphs and scenarios.
// Exit status: 0 success, 2 bad input (every error as FILE:LINE:COL: error: KEY.PATH: message),
// 1 any other failure.
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "framework/graph_builder.h"
#include "framework/graph_printer.h"
#include "framework/reference_doc.h"

namespace {

constexpr int kExitBadInput = 2;

int validate(const std::vector<std::string>& files) {
  int status = 0;
  for (const auto& file : files) {
    try {
      auto graph = mvdc::load_graph_file(file);
      std::cout << file << ": ok (" << graph->nodes().size() << " nodes)\n";
    } catch (const mvdc::ConfigError& e) {
      std::cerr << e.what() << '\n';
      status = kExitBadInput;
    }
  }
  return status;
}

int print_graph(const std::string& file, bool dot) {
  try {
    auto graph = mvdc::load_graph_file(file);
    std::cout << (dot ? mvdc::graph_to_dot(*graph) : mvdc::graph_to_text(*graph));
    return 0;
  } catch (const mvdc::ConfigError& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"mvdc: force control with multiple virtual dynamics"};
  app.require_subcommand(1);

  std::vector<std::string> validate_files;
  auto* validate_cmd = app.add_subcommand("validate", "check graph files; every error as FILE:LINE:COL, exit status 2");
  validate_cmd->add_option("files", validate_files, "graph YAML files")->required()->check(CLI::ExistingFile);

  std::string graph_file;
  bool dot = false;
  auto* graph_cmd = app.add_subcommand("graph", "print the resolved graph in evaluation order with every parameter");
  graph_cmd->add_option("file", graph_file, "graph YAML file")->required();
  graph_cmd->add_flag("--dot", dot, "print Graphviz dot instead");

  auto* reference_cmd = app.add_subcommand("reference", "print the YAML reference (Markdown) of every built-in type");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }
  try {
    if (*validate_cmd) return validate(validate_files);
    if (*graph_cmd) return print_graph(graph_file, dot);
    if (*reference_cmd) {
      std::cout << mvdc::yaml_reference_markdown(mvdc::Registry::with_builtins());
      return 0;
    }
  } catch (const std::exception& e) {
    std::cerr << "mvdc: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
