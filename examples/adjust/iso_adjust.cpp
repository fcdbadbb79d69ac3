// iso_adjust: the whole chain on a project file (docs/formats.md): read, check, approximate values,
// adjust, data snooping, report.
//
//   iso_adjust PROJECT [--json FILE] [--report FILE] [--svg DIR] [--ply FILE] [--backend NAME] [--threads N]
//              [--quiet]
//
// Estimated / fixed / observations: as the project's method preset and overrides say (EO, points,
// and the free IO subset, lever-arm, boresight, dt, GNSS shift per strip). Backend: the project's
// "backend" key or --backend (names in examples/common/orient_backends.hpp). Output paths on the
// command line override the project's "outputs"; relative paths in the project are relative to it.
// Progress (one line per stage and per iteration) goes to stderr, the text report to stdout
// (unless --quiet).
//
// Exit codes: 0 adjusted; 1 input error (usage, unreadable or invalid project, tables or block, an
// output that cannot be written); 2 numerical failure (no datum, rank defect, divergence).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <iso/io/project.hpp>
#include <iso/method/direct.hpp>
#include <iso/report/json_report.hpp>
#include <iso/report/ply_export.hpp>
#include <iso/report/residual_plots.hpp>
#include <iso/report/text_report.hpp>

#include "orient_backends.hpp"

namespace {

constexpr int kOk = 0, kInputError = 1, kNumericalFailure = 2;

void usage(std::FILE* f) {
  std::fprintf(f,
               "usage: iso_adjust PROJECT [--json FILE] [--report FILE] [--svg DIR] [--ply FILE] [--backend NAME] "
               "[--threads N] [--quiet]\n"
               "  PROJECT    project file (JSON with comments, docs/formats.md)\n"
               "  --json     write the JSON report (keys in docs/report.md)\n"
               "  --report   write the Markdown report\n"
               "  --svg      write the residual plots (SVG) into this directory (created)\n"
               "  --ply      write cameras, points and error ellipsoids (PLY)\n"
               "  --backend  override the project's backend: auto (the default: dense or sparse reduced camera\n"
               "             system by its size and fill), lm-schur-dense, lm-schur-sparse, lm-schur-pcg,\n"
               "             gn-schur-dense, lm-sparse-cholesky, lm-dense\n"
               "  --threads  threads of the solver and the stochastic output (1 to 256, default 1; results are\n"
               "             bit-identical for a fixed count and agree to rounding across counts)\n"
               "  --quiet    no report on stdout\n"
               "exit codes: 0 ok, 1 input error, 2 numerical failure\n");
}

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

bool numerical(iso::core::StatusCode c) {
  return c == iso::core::StatusCode::kRankDeficient || c == iso::core::StatusCode::kNumericalFailure ||
         c == iso::core::StatusCode::kNotConverged;
}

}  // namespace

int main(int argc, char** argv) {
  std::string project_path, json, md, svg, ply, backend, threads_text;
  bool quiet = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](std::string& out) {
      if (i + 1 >= argc || argv[i + 1][0] == '\0') {
        std::fprintf(stderr, "iso_adjust: option %s needs a value\n", a.c_str());
        return false;
      }
      out = argv[++i];
      return true;
    };
    bool ok = true;
    if (a == "--json") ok = value(json);
    else if (a == "--report") ok = value(md);
    else if (a == "--svg") ok = value(svg);
    else if (a == "--ply") ok = value(ply);
    else if (a == "--backend") ok = value(backend);
    else if (a == "--threads") ok = value(threads_text);
    else if (a == "--quiet") quiet = true;
    else if (a == "-h" || a == "--help") {
      usage(stdout);
      return kOk;
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "iso_adjust: unknown option '%s'\n", a.c_str());
      usage(stderr);
      return kInputError;
    } else if (project_path.empty()) {
      project_path = a;
    } else {
      std::fprintf(stderr, "iso_adjust: unexpected argument '%s' (one PROJECT only)\n", a.c_str());
      return kInputError;
    }
    if (!ok) return kInputError;
  }
  if (project_path.empty()) {
    usage(stderr);
    return kInputError;
  }
  int threads = 1;
  if (!threads_text.empty()) {
    char* end = nullptr;
    const long t = std::strtol(threads_text.c_str(), &end, 10);
    if (end == threads_text.c_str() || *end != '\0' || t < 1 || t > 256) {
      std::fprintf(stderr, "iso_adjust: --threads: '%s' is not a whole number from 1 to 256\n", threads_text.c_str());
      return kInputError;
    }
    threads = static_cast<int>(t);
  }
  const auto t0 = std::chrono::steady_clock::now();

  // 1. Read.
  auto project = iso::io::load_project(project_path);
  if (!project.ok()) {
    std::fprintf(stderr, "iso_adjust: %s\n", project.status().to_string().c_str());
    return kInputError;
  }
  iso::io::Project& p = *project;
  if (!backend.empty()) {
    auto b = iso::io::backend_name_check(backend);
    if (!b.ok()) {
      std::fprintf(stderr, "iso_adjust: --backend: %s\n", b.status().message().c_str());
      return kInputError;
    }
    p.backend = *b;
  }
  auto& blk = p.block;
  std::fprintf(stderr, "[1/5] read %s: %zu cameras, %zu images, %zu points, %zu image observations, %zu aerial (%.2f s)\n",
               project_path.c_str(), blk.cameras.size(), blk.images.size(), blk.points.size(), blk.measurements.size(),
               blk.aerial.size(), since(t0));

  // 2. Check.
  if (auto s = blk.validate(); !s.ok()) {
    std::fprintf(stderr, "iso_adjust: %s: %s\n", project_path.c_str(), s.to_string().c_str());
    return kInputError;
  }
  for (const auto& n : p.notes) std::fprintf(stderr, "      note: %s\n", n.c_str());
  std::fprintf(stderr, "[2/5] checked: frame %s, method %s, backend %s\n", p.frame.crs.c_str(), p.config.name.c_str(),
               p.backend.c_str());

  // 3. Approximate values: images without EO take the direct georeferencing of their GNSS/IMU
  // observation (tie points are intersected inside the adjustment).
  int from_gnss = 0, missing = 0;
  for (const auto& im : blk.images) missing += im.has_eo ? 0 : 1;
  if (missing > 0) {
    auto dg = iso::method::direct_georeferencing(blk);
    if (dg.ok()) {
      for (std::size_t i = 0; i < blk.images.size(); ++i)
        if (!blk.images[i].has_eo && dg->block.images[i].has_eo) {
          blk.images[i].x0_in_m = dg->block.images[i].x0_in_m;
          blk.images[i].w_m_from_c = dg->block.images[i].w_m_from_c;
          blk.images[i].has_eo = true;
          ++from_gnss;
        }
    }
  }
  std::fprintf(stderr, "[3/5] approximate values: %zu images with EO (%d from GNSS/IMU by direct georeferencing)\n",
               blk.images.size() - static_cast<std::size_t>(missing - from_gnss), from_gnss);

  // 4. Adjust (+ data snooping when configured).
  iso::solve::SolverOptions options;
  options.num_threads = threads;
  options.iteration_callback = [](const iso::solve::IterationLog& l) {
    std::fprintf(stderr, "      iteration %3d  cost %.6e  max|dx| %.3e  %s (%.2f s)\n", l.iteration, l.cost,
                 l.max_correction, l.iteration == 0 ? "initial" : (l.step_accepted ? "accepted" : "rejected"),
                 l.seconds_total);
  };
  std::fprintf(stderr, "[4/5] adjust: %s with %s, %d thread%s%s\n", p.config.name.c_str(), p.backend.c_str(), threads,
               threads == 1 ? "" : "s", p.config.data_snooping ? " and data snooping" : "");
  auto result = iso_examples::orient(p.backend, blk, p.config, options);
  if (!result.ok()) {
    std::fprintf(stderr, "iso_adjust: %s\n", result.status().to_string().c_str());
    return numerical(result.status().code()) ? kNumericalFailure : kInputError;
  }
  result->seconds = since(t0);
  std::fprintf(stderr, "      sigma0 %.4f, redundancy %d, %zu rejected, %d check points (%.2f s)\n", result->sigma0,
               result->redundancy, result->rejected.size(), result->checkpoints.count, since(t0));

  // 5. Report.
  auto out = [&](const std::string& flag, const std::string& in_project) -> std::string {
    if (!flag.empty()) return flag;
    return in_project.empty() ? std::string() : p.resolve(in_project).string();
  };
  const std::string json_path = out(json, p.outputs.json), md_path = out(md, p.outputs.report),
                    svg_dir = out(svg, p.outputs.svg_dir), ply_path = out(ply, p.outputs.ply);
  iso::report::TextReportOptions text;
  text.title = "iso_adjust: " + (p.name.empty() ? project_path : p.name);
  int failed = 0;
  for (const std::string* f : {&json_path, &md_path, &ply_path})  // output folders are created
    if (!f->empty()) {
      const auto parent = std::filesystem::path(*f).parent_path();
      std::error_code ec;
      if (!parent.empty()) std::filesystem::create_directories(parent, ec);
    }
  auto check = [&](const iso::core::Status& s, const std::string& what) {
    if (!s.ok()) {
      std::fprintf(stderr, "iso_adjust: %s: %s\n", what.c_str(), s.to_string().c_str());
      ++failed;
    } else {
      std::fprintf(stderr, "      wrote %s\n", what.c_str());
    }
  };
  if (!json_path.empty()) check(iso::report::write_json_report(*result, json_path), json_path);
  if (!md_path.empty()) {
    auto mdo = text;
    mdo.format = iso::report::TextFormat::kMarkdown;
    check(iso::report::write_text_report(*result, md_path, mdo), md_path);
  }
  if (!svg_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(svg_dir, ec);
    if (ec) {
      check(iso::core::Status::io_error("cannot create directory: " + ec.message()), svg_dir);
    } else {
      auto w = iso::report::write_residual_plots(*result, svg_dir);
      check(w.ok() ? iso::core::Status{} : w.status(), svg_dir + "/ (" + std::to_string(w.ok() ? w->size() : 0) + " SVG)");
    }
  }
  if (!ply_path.empty()) check(iso::report::write_ply(*result, ply_path), ply_path);
  std::fprintf(stderr, "[5/5] report (%.2f s)\n", since(t0));
  if (!quiet) std::fputs(iso::report::text_report(*result, text).c_str(), stdout);
  return failed > 0 ? kInputError : kOk;
}
