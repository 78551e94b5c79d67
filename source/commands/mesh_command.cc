#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/data_out.h>

#include <grainczm/base/exceptions.h>
#include <grainczm/base/output_directory.h>
#include <grainczm/base/parameter_file.h>
#include <grainczm/commands/commands.h>
#include <grainczm/geometry/grain_structure.h>
#include <grainczm/materials/material_library.h>
#include <grainczm/mesh/grain_mesh.h>
#include <grainczm/mesh/grain_mesh_reader.h>
#include <grainczm/output/line_cells_vtu.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace grainczm
{
  namespace Commands
  {
    namespace
    {
      using dealii::ParameterHandler;

      /// Subsection "Mesh output": where `grainczm mesh` writes.
      struct MeshOutput
      {
        std::string mesh_file;
        std::string directory;
        bool        make_plots;

        static void
        declare_parameters(ParameterHandler &prm)
        {
          namespace Patterns = dealii::Patterns;
          prm.enter_subsection("Mesh output");
          prm.declare_entry("Mesh file",
                            "meshes/specimen.msh",
                            Patterns::FileName(),
                            "The grain mesh written (gmsh MSH 4.1), relative "
                            "to the working directory.");
          prm.declare_entry("Output directory",
                            "output/mesh",
                            Patterns::DirectoryName(),
                            "Where statistics, VTU files and pictures go.");
          prm.declare_entry("Make plots",
                            "true",
                            Patterns::Bool(),
                            "Draw grains.png and abundance.png with "
                            "scripts/plot_grains.py (python3-matplotlib).");
          prm.leave_subsection();
        }

        void
        parse_parameters(ParameterHandler &prm)
        {
          prm.enter_subsection("Mesh output");
          mesh_file  = prm.get("Mesh file");
          directory  = prm.get("Output directory");
          make_plots = prm.get_bool("Make plots");
          prm.leave_subsection();
        }
      };


      // The grain-boundary segments as VTU line cells, coloured by type.
      void
      write_interfaces_vtu(const std::filesystem::path    &file,
                           const dealii::Triangulation<2> &triangulation,
                           const Mesh::GrainMeshData      &data)
      {
        std::vector<dealii::Triangulation<2>::active_cell_iterator> cells;
        for (const auto &cell : triangulation.active_cell_iterators())
          cells.push_back(cell);
        Output::LineCells   lines;
        std::vector<double> types;
        for (const auto &pair : data.interfaces)
          {
            const auto face = cells[pair.cell_a]->face(pair.face_a);
            for (unsigned int v = 0; v < 2; ++v)
              lines.points.push_back({face->vertex(v)[0], face->vertex(v)[1]});
            types.push_back(pair.interface_type);
          }
        lines.cell_data.emplace_back("interface_type", types);
        Output::write_line_cells_vtu(file, lines);
      }
    } // namespace

    void
    declare_mesh_output_parameters(ParameterHandler &prm)
    {
      MeshOutput::declare_parameters(prm);
    }

    void
    declare_mesh_defaults(ParameterHandler &prm)
    {
      Materials::MaterialLibrary::declare_parameters(prm);
      Geometry::Specimen::declare_parameters(prm);
      Geometry::TessellationParameters::declare_parameters(prm);
      Mesh::MeshParameters::declare_parameters(prm);
      MeshOutput::declare_parameters(prm);
    }

    void
    run_mesh(const ParameterFile &file)
    {
      ParameterHandler prm;
      Materials::MaterialLibrary::declare_parameters(prm, file);
      Geometry::Specimen::declare_parameters(prm);
      Geometry::TessellationParameters::declare_parameters(prm);
      Mesh::MeshParameters::declare_parameters(prm);
      MeshOutput::declare_parameters(prm);
      file.parse(prm);

      Materials::MaterialLibrary materials;
      materials.parse_parameters(prm);
      Geometry::Specimen specimen;
      specimen.parse_parameters(prm);
      Geometry::TessellationParameters tessellation;
      tessellation.parse_parameters(prm);
      Mesh::MeshParameters mesh_parameters;
      mesh_parameters.parse_parameters(prm);
      MeshOutput output;
      output.parse_parameters(prm);

      const std::filesystem::path out_dir =
        prepare_output_directory(output.directory,
                                 "Mesh output/Output directory",
                                 prm);
      create_parent_directory(output.mesh_file, "Mesh output/Mesh file");

      dealii::Timer                  timer;
      const Geometry::GrainStructure structure(specimen,
                                               tessellation,
                                               materials);
      const double                   time_tessellation = timer.wall_time();
      structure.print_statistics(std::cout);
      {
        std::ofstream csv(out_dir / "grains.csv");
        structure.write_csv(csv);
      }

      timer.restart();
      const Mesh::GrainMesh mesh =
        Mesh::mesh_grain_structure(structure, mesh_parameters);
      {
        std::ofstream msh(output.mesh_file);
        if (!msh)
          throw InputError("Mesh output/Mesh file: cannot write '" +
                           output.mesh_file + "'.");
        mesh.write_msh(msh, materials);
      }
      const double time_mesh = timer.wall_time();

      timer.restart();
      dealii::Triangulation<2>  triangulation;
      const Mesh::GrainMeshData data =
        Mesh::read_grain_mesh(output.mesh_file, materials, triangulation);
      const double time_read = timer.wall_time();

      // The mesh must carry exactly the tessellation's grain boundaries.
      const double expected = structure.interface_length();
      if (std::abs(data.interface_length - expected) > 1e-9 * expected ||
          data.interfaces.size() != mesh.interface_segments.size() ||
          data.n_grains != structure.grains().size())
        throw InputError(
          "Internal mesh error: the mesh read back has " +
          std::to_string(data.interfaces.size()) + " interface pairs over " +
          std::to_string(data.interface_length) + " m and " +
          std::to_string(data.n_grains) + " grains; the tessellation has " +
          std::to_string(mesh.interface_segments.size()) + " segments over " +
          std::to_string(expected) + " m and " +
          std::to_string(structure.grains().size()) + " grains.");

      std::cout << "Mesh: " << triangulation.n_active_cells() << " cells, "
                << triangulation.n_used_vertices()
                << " nodes (grain-boundary nodes duplicated), "
                << data.interfaces.size() << " interface segments over "
                << data.interface_length * 1e3
                << " mm (tessellation: " << expected * 1e3 << " mm)\n"
                << "      worst element quality (scaled Jacobian) "
                << mesh.worst_quality() << ", shortest grain edge "
                << structure.minimum_edge_length() * 1e3 << " mm\n"
                << "Time: tessellation " << time_tessellation << " s, meshing "
                << time_mesh << " s, reading into deal.II " << time_read
                << " s\n"
                << "Written: " << output.mesh_file << ", "
                << (out_dir / "grains.vtu").string() << ", "
                << (out_dir / "interfaces.vtu").string() << "\n";

      {
        dealii::Vector<double> mineral(triangulation.n_active_cells()),
          grain(triangulation.n_active_cells());
        for (const auto &cell : triangulation.active_cell_iterators())
          {
            mineral[cell->active_cell_index()] = cell->material_id();
            grain[cell->active_cell_index()] =
              data.cell_grain[cell->active_cell_index()];
          }
        dealii::DataOut<2> data_out;
        data_out.attach_triangulation(triangulation);
        data_out.add_data_vector(mineral, "mineral");
        data_out.add_data_vector(grain, "grain");
        data_out.build_patches();
        std::ofstream vtu(out_dir / "grains.vtu");
        data_out.write_vtu(vtu);
      }
      write_interfaces_vtu(out_dir / "interfaces.vtu", triangulation, data);
      {
        std::ofstream stats(out_dir / "abundance.csv");
        stats
          << "mineral,target_fraction,model_fraction,target_diameter_m,model_diameter_m\n";
        const auto fractions = structure.area_fractions();
        const auto diameters = structure.mean_equivalent_diameters();
        double     total     = 0;
        for (unsigned int m = 0; m < materials.n_minerals(); ++m)
          total += materials.mineral(m).abundance;
        for (unsigned int m = 0; m < materials.n_minerals(); ++m)
          stats << materials.mineral(m).name << ','
                << materials.mineral(m).abundance / total << ',' << fractions[m]
                << ',' << structure.nominal_grain_size(m) << ',' << diameters[m]
                << '\n';
      }
      if (output.make_plots)
        {
          const std::string command =
            "/usr/bin/python3 " + std::string(GRAINCZM_SOURCE_DIR) +
            "/scripts/plot_grains.py '" + out_dir.string() + "'";
          if (std::system(command.c_str()) != 0)
            std::cerr
              << "Warning: the pictures could not be drawn (is "
                 "python3-matplotlib installed?). The data are complete.\n";
          else
            std::cout << "Pictures: " << (out_dir / "grains.png").string()
                      << ", " << (out_dir / "abundance.png").string() << "\n";
        }
    }
  } // namespace Commands
} // namespace grainczm
