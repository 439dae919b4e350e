// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
// The doaslam command line. Exit codes: 0 ok, 1 runtime failure, 2 bad usage, bad input or a file
// that cannot be read or written.
#include <cstdio>
#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>
#include <opencv2/core.hpp>

#include "cli_util.hpp"
#include "commands.hpp"
#include "doaslam/error.hpp"
#include "doaslam/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"doaslam: audio-visual dynamic SLAM toolkit (DOA-masked RGB-D odometry)", "doaslam"};
  app.set_version_flag("--version", std::string("doaslam ") + doaslam::kVersion);
  doaslam::apps::RequireOneSubcommand(app);
  // OpenCV's own workers off: results are reproducible, and the pipeline's two threads are the
  // only parallelism
  cv::setNumThreads(1);
  doaslam::apps::RegisterInfoCommand(app);
  doaslam::apps::RegisterLeaderboardCommand(app);
  doaslam::apps::RegisterDoaCommand(app);
  doaslam::apps::RegisterEvalCommand(app);
  doaslam::apps::RegisterRirCommand(app);
  doaslam::apps::RegisterRunCommand(app);
  doaslam::apps::RegisterSimulateCommand(app);
  doaslam::apps::RegisterBenchCommand(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const doaslam::IoError& e) {
    std::cerr << "doaslam: error: " << e.what() << "\n";
    return 2;
  } catch (const doaslam::InputError& e) {
    std::cerr << "doaslam: error: " << e.what() << "\n";
    return 2;
  } catch (const doaslam::ConfigError& e) {
    std::cerr << "doaslam: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "doaslam: failed: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
