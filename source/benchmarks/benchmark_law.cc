// Throughput of the interface law on one core: traction + tangent
// evaluations per second (implicit assembly) and traction-only evaluations
// per second (explicit steps), over a mix of states on every branch, for all
// interface types of the material file. Usage: benchmark_law <file.prm>
#include <deal.II/base/mpi.h>

#include <grainczm/base/exceptions.h>
#include <grainczm/base/parameter_file.h>
#include <grainczm/cohesive_law/cohesive_law.h>
#include <grainczm/cohesive_law/point_driver.h>
#include <grainczm/materials/material_library.h>

#include <chrono>
#include <iostream>
#include <random>

using namespace grainczm;

namespace
{
  struct Sample
  {
    dealii::Tensor<1, 2>       jump;
    CohesiveLaw::History<2>    history;
    const CohesiveLaw::Law<2> *law;
  };
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (argc != 2)
    {
      std::cerr << "usage: benchmark_law <file.prm>\n";
      return 1;
    }
  try
    {
      const ParameterFile      file(argv[1]);
      dealii::ParameterHandler prm;
      Materials::MaterialLibrary::declare_parameters(prm, file);
      file.parse(prm);
      Materials::MaterialLibrary materials;
      materials.parse_parameters(prm);

      std::vector<CohesiveLaw::Law<2>> laws;
      for (unsigned int id = 1; id <= materials.n_interface_types(); ++id)
        laws.emplace_back(materials.interface_properties(id));

      // States on every branch: pre-peak tension/compression, softening,
      // secant unloading, friction; a third of them with damage history.
      std::mt19937                           random(1);
      std::uniform_real_distribution<double> uniform(0., 1.);
      std::vector<Sample>                    samples(4096);
      for (unsigned int i = 0; i < samples.size(); ++i)
        {
          Sample &sample   = samples[i];
          sample.law       = &laws[i % laws.size()];
          const auto  &p   = sample.law->properties();
          const double u_p = p.peak_opening(), s_p = p.peak_slip(0.);
          const double L = p.mode_I_softening_length();
          sample.jump[0] = (uniform(random) - 0.4) * (u_p + 0.6 * L);
          sample.jump[1] = (uniform(random) - 0.5) * 6 * s_p;
          if (i % 3 == 0)
            {
              CohesiveLaw::PointDriver<2> driver(*sample.law);
              driver.move_to(1.3 * sample.jump, 20);
              sample.history = driver.history();
            }
        }

      const unsigned int n_evaluations = 20'000'000;
      double             checksum      = 0;
      const auto         run           = [&](const bool with_tangent) {
        const auto start = std::chrono::steady_clock::now();
        for (unsigned int n = 0; n < n_evaluations; ++n)
          {
            const Sample &s = samples[n % samples.size()];
            if (with_tangent)
              {
                const auto r = s.law->evaluate(s.jump, s.history);
                checksum += r.traction[0] + r.tangent[1][1];
              }
            else
              {
                CohesiveLaw::History<2> updated;
                checksum += s.law->traction(s.jump, s.history, updated)[1];
              }
          }
        const std::chrono::duration<double> elapsed =
          std::chrono::steady_clock::now() - start;
        return n_evaluations / elapsed.count();
      };
      const double with_tangent  = run(true);
      const double traction_only = run(false);
      std::cout << "law evaluations (2D, " << samples.size()
                << " states on all branches, " << laws.size()
                << " interface types, one core)\n";
      std::cout << "  traction + tangent: " << with_tangent / 1e6
                << " million per second (target >= 10)\n";
      std::cout << "  traction only:      " << traction_only / 1e6
                << " million per second\n";
      std::cout << "  (checksum " << checksum << ")\n";
    }
  catch (const InputError &error)
    {
      std::cerr << "benchmark_law: error: " << error.what() << "\n";
      return 1;
    }
  return 0;
}
