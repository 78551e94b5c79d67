#include <grainczm/base/exceptions.h>
#include <grainczm/base/output_directory.h>
#include <grainczm/base/parameter_file.h>
#include <grainczm/cohesive_law/point_driver.h>
#include <grainczm/cohesive_law/softening_function.h>
#include <grainczm/commands/commands.h>
#include <grainczm/materials/material_library.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>

namespace grainczm
{
  namespace Commands
  {
    namespace
    {
      using dealii::ParameterHandler;
      using Tensor = dealii::Tensor<1, 2>;

      /// Subsection "Law demonstration": which paths `grainczm law` drives.
      struct LawDemonstration
      {
        unsigned int interface_type;
        std::string  output_directory;
        unsigned int steps_per_segment;
        double       shear_path_compression; // [Pa]
        double       mixed_path_angle;       // [rad]
        double       unloading_damage;       // [-]
        double       maximum_compression;    // [Pa]
        bool         make_plots;

        static void
        declare_parameters(ParameterHandler &prm)
        {
          namespace Patterns = dealii::Patterns;
          prm.enter_subsection("Law demonstration");
          prm.declare_entry("Interface type",
                            "1",
                            Patterns::Integer(1),
                            "Interface type (1-based, Table 3) whose law is "
                            "driven.");
          prm.declare_entry("Output directory",
                            "output/law_demo",
                            Patterns::DirectoryName(),
                            "Where the CSV files, parameters.prm and the PNG "
                            "plot are written (created if missing).");
          prm.declare_entry("Steps per segment",
                            "2000",
                            Patterns::Integer(10),
                            "Number of equal jump increments on each straight "
                            "segment of a path [-].");
          prm.declare_entry("Normal compression on the shear path (MPa)",
                            "10",
                            Patterns::Double(0),
                            "Constant compressive normal stress sigma_n held "
                            "while the shear path slides, in MPa.");
          prm.declare_entry("Mixed path angle (degrees)",
                            "45",
                            Patterns::Double(0, 90),
                            "Angle theta of the proportional path u = t cos "
                            "theta u_res, s = t sin theta s_res, in degrees.");
          prm.declare_entry("Unloading damage",
                            "0.3",
                            Patterns::Double(0, 1),
                            "Damage D at which the load-unload-reload path "
                            "turns back to zero opening [-].");
          prm.declare_entry("Maximum compression (MPa)",
                            "300",
                            Patterns::Double(0),
                            "Largest normal stress of the compression path, "
                            "in MPa.");
          prm.declare_entry("Make plots",
                            "true",
                            Patterns::Bool(),
                            "Draw law_curves.png with scripts/plot_law.py "
                            "(needs python3-matplotlib).");
          prm.leave_subsection();
        }

        void
        parse_parameters(ParameterHandler &prm)
        {
          prm.enter_subsection("Law demonstration");
          interface_type    = prm.get_integer("Interface type");
          output_directory  = prm.get("Output directory");
          steps_per_segment = prm.get_integer("Steps per segment");
          shear_path_compression =
            prm.get_double("Normal compression on the shear path (MPa)") * 1e6;
          mixed_path_angle =
            prm.get_double("Mixed path angle (degrees)") * M_PI / 180.;
          unloading_damage = prm.get_double("Unloading damage");
          maximum_compression =
            prm.get_double("Maximum compression (MPa)") * 1e6;
          make_plots = prm.get_bool("Make plots");
          prm.leave_subsection();
        }
      };

      /// Closure w > 0 at which the Bandis law (eq. 16) carries sigma.
      double
      closure_for_stress(const CohesiveLaw::InterfaceProperties &p,
                         const double                            sigma)
      {
        const double k = p.normal_stiffness, u_max = p.maximum_closure;
        const double r = p.closure_linearization_ratio;
        const double w = sigma / (k + sigma / u_max);
        if (w <= r * u_max)
          return w;
        const double sigma_limit = k * r * u_max / (1. - r);
        return r * u_max + (sigma - sigma_limit) * (1. - r) * (1. - r) / k;
      }

      Tensor
      jump(const double opening, const double slip)
      {
        Tensor t;
        t[0] = opening;
        t[1] = slip;
        return t;
      }

      void
      write(const std::filesystem::path       &file,
            const CohesiveLaw::PointDriver<2> &driver)
      {
        std::ofstream out(file);
        if (!out)
          throw InputError("Cannot write '" + file.string() + "'.");
        driver.write_csv(out);
      }

      double
      peak(const CohesiveLaw::PointDriver<2> &driver, const unsigned int c)
      {
        double result = 0;
        for (const auto &r : driver.records())
          result = std::max(result, std::abs(r.traction[c]));
        return result;
      }
    } // namespace

    void
    declare_law_defaults(ParameterHandler &prm)
    {
      Materials::MaterialLibrary::declare_parameters(prm);
      LawDemonstration::declare_parameters(prm);
    }

    void
    run_law(const ParameterFile &file)
    {
      ParameterHandler prm;
      Materials::MaterialLibrary::declare_parameters(prm, file);
      LawDemonstration::declare_parameters(prm);
      file.parse(prm);

      Materials::MaterialLibrary materials;
      materials.parse_parameters(prm);
      LawDemonstration demo;
      demo.parse_parameters(prm);
      if (demo.interface_type > materials.n_interface_types())
        throw InputError("Law demonstration/Interface type = " +
                         std::to_string(demo.interface_type) +
                         " does not exist; allowed: 1.." +
                         std::to_string(materials.n_interface_types()) + ".");

      const std::filesystem::path out_dir =
        prepare_output_directory(demo.output_directory,
                                 "Law demonstration/Output directory",
                                 prm);

      const auto props = materials.interface_properties(demo.interface_type);
      const CohesiveLaw::Law<2> law(props);
      const unsigned int        n     = demo.steps_per_segment;
      const double              u_p   = props.peak_opening();
      const double              u_res = u_p + props.mode_I_softening_length();
      const double              f_t   = props.tensile_strength;
      const double              k_n   = props.normal_stiffness;

      std::cout << "Interface type " << demo.interface_type
                << ", softening length rule: "
                << CohesiveLaw::to_string(props.softening_length_rule) << "\n";
      std::cout << std::setprecision(5);

      // 1. Pure opening to beyond u_res (eq. 4).
      CohesiveLaw::PointDriver<2> opening(law);
      opening.move_to(jump(1.2 * u_res, 0.), n);
      write(out_dir / "opening.csv", opening);
      const double expected_work =
        (std::exp(2.) - 2. * std::exp(1.)) * f_t * f_t / k_n +
        CohesiveLaw::SofteningFunction::integral * f_t * (u_res - u_p);
      std::cout << "opening:     peak " << peak(opening, 0) / 1e6
                << " MPa (f_t = " << f_t / 1e6 << "), work to separation "
                << opening.records().back().work << " J/m^2 (analytical "
                << expected_work << ")\n";

      // 2. Closure to sigma_n, then slip under constant compression (eq. 5).
      const double sigma_n = demo.shear_path_compression;
      const double w       = closure_for_stress(props, sigma_n);
      const double s_res =
        props.peak_slip(sigma_n) + props.mode_II_softening_length(sigma_n);
      CohesiveLaw::PointDriver<2> shear(law);
      shear.move_to(jump(-w, 0.), n / 10);
      shear.move_to(jump(-w, 1.3 * s_res), n);
      write(out_dir / "shear.csv", shear);
      std::cout << "shear:       peak " << peak(shear, 1) / 1e6
                << " MPa (c + sigma_n tan phi = "
                << props.shear_strength(sigma_n) / 1e6 << "), residual "
                << std::abs(shear.records().back().traction[1]) / 1e6
                << " MPa (sigma_n tan phi_res = "
                << props.residual_shear_strength(sigma_n) / 1e6 << ")\n";

      // 3. Proportional mixed path (eq. 8).
      const double s_res0 =
        props.peak_slip(0.) + props.mode_II_softening_length(0.);
      CohesiveLaw::PointDriver<2> mixed(law);
      mixed.move_to(jump(1.2 * u_res * std::cos(demo.mixed_path_angle),
                         1.2 * s_res0 * std::sin(demo.mixed_path_angle)),
                    n);
      write(out_dir / "mixed.csv", mixed);
      std::cout << "mixed:       peak normal " << peak(mixed, 0) / 1e6
                << " MPa, peak shear " << peak(mixed, 1) / 1e6 << " MPa, work "
                << mixed.records().back().work << " J/m^2\n";

      // 4. Load, unload to zero, reload past the envelope (secant rule).
      const double u_turn =
        u_p + demo.unloading_damage * props.mode_I_softening_length();
      CohesiveLaw::PointDriver<2> cycle(law);
      cycle.move_to(jump(u_turn, 0.), n);
      cycle.move_to(jump(0., 0.), n / 2);
      cycle.move_to(jump(1.1 * u_res, 0.), n);
      write(out_dir / "unload_reload.csv", cycle);
      std::cout << "cycle:       turned at D = " << demo.unloading_damage
                << ", secant stiffness "
                << CohesiveLaw::SofteningFunction::chi(demo.unloading_damage) *
                     f_t / u_turn / 1e9
                << " GPa/m\n";

      // 5. Compression: Bandis closure (eq. 16) with its linear continuation.
      CohesiveLaw::PointDriver<2> compression(law);
      compression.move_to(
        jump(-closure_for_stress(props, demo.maximum_compression), 0.), n);
      write(out_dir / "compression.csv", compression);
      std::cout << "compression: closure "
                << -compression.records().back().jump[0] * 1e6 << " um at "
                << demo.maximum_compression / 1e6
                << " MPa (u_max = " << props.maximum_closure * 1e6 << " um)\n";

      std::cout << "CSV files written to " << out_dir.string() << "\n";
      if (demo.make_plots)
        {
          const std::string command =
            "/usr/bin/python3 " + std::string(GRAINCZM_SOURCE_DIR) +
            "/scripts/plot_law.py '" + out_dir.string() + "'";
          if (std::system(command.c_str()) != 0)
            std::cerr << "Warning: the plot could not be drawn (is "
                         "python3-matplotlib installed? scripts/install.sh "
                         "installs it). The CSV files are complete.\n";
          else
            std::cout << "Plot: " << (out_dir / "law_curves.png").string()
                      << "\n";
        }
    }
  } // namespace Commands
} // namespace grainczm
