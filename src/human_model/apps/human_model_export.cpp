// Writes the human body as URDF (and its head mesh beside it):
//   human_model_export --sex male|female [--radius-scale S --height-scale S] -o human.urdf
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "human_model/body.hpp"
#include "human_model/export_files.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Write Assistive Gym's human body as URDF plus its head mesh (OBJ)."};
  std::string sex;
  std::string output;
  human_model::BodyParams params;
  app.add_option("--sex", sex, "male or female")->required();
  app.add_option("--radius-scale", params.radius_scale, "scale of limb and torso radii (> 0)")
      ->capture_default_str();
  app.add_option("--height-scale", params.height_scale, "scale of lengths along the body (> 0)")
      ->capture_default_str();
  app.add_option("-o,--output", output, "URDF file to write; the head mesh goes beside it")
      ->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  }
  try {
    params.sex = human_model::parse_sex(sex, "--sex");
    const human_model::ExportedFiles files =
        human_model::export_urdf_files(human_model::build_body(params), output);
    std::cout << "wrote " << files.urdf_path << " and " << files.head_mesh_path << '\n';
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  }
  return 0;
}
