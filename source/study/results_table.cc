#include <grainczm/study/mesh_sequence.h>
#include <grainczm/study/results_table.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <map>
#include <optional>
#include <sstream>

namespace grainczm
{
  namespace Study
  {
    namespace
    {
      using Lab::TestResult;
      using Kind = Lab::TestSpecification::Kind;

      /// A measured property of a test, absent where the test does not
      /// measure it (no peak, a disc's E).
      struct Property
      {
        const char                                              *column;
        const char                                              *title;
        std::function<std::optional<double>(const TestResult &)> value;
        /// Analysed along a mesh sequence.
        bool sequence;
      };

      std::optional<double>
      if_compression(const TestResult &r, const double v)
      {
        return r.test.kind == Kind::brazilian ? std::nullopt :
                                                std::optional<double>(v);
      }

      std::optional<double>
      crack_length(const TestResult &r, const unsigned int mode)
      {
        return mode < r.crack_length.size() ?
                 std::optional<double>(r.crack_length[mode] * 1e3) :
                 std::nullopt;
      }

      const std::vector<Property> &
      properties()
      {
        static const std::vector<Property> all = {
          {"peak_MPa",
           "peak (BTS for the disc) MPa",
           [](const TestResult &r) {
             return r.peak_found ? std::optional<double>(r.peak_stress * 1e-6) :
                                   std::nullopt;
           },
           true},
          {"peak_unbalanced_ratio",
           "unbalanced ratio at the peak",
           [](const TestResult &r) {
             return r.peak_found && r.peak_unbalanced_ratio >= 0 ?
                      std::optional<double>(r.peak_unbalanced_ratio) :
                      std::nullopt;
           },
           false},
          {"largest_stress_MPa",
           "largest MPa",
           [](const TestResult &r) {
             return std::optional<double>(r.largest_stress * 1e-6);
           },
           false},
          {"modulus_3d_GPa",
           "E 3D GPa",
           [](const TestResult &r) {
             return if_compression(r, r.three_d.modulus * 1e-9);
           },
           true},
          {"poisson_3d",
           "nu 3D",
           [](const TestResult &r) {
             return if_compression(r, r.three_d.poisson);
           },
           true},
          {"apparent_modulus_GPa",
           "E apparent GPa",
           [](const TestResult &r) {
             return if_compression(r, r.apparent.modulus * 1e-9);
           },
           false},
          {"apparent_poisson",
           "nu apparent",
           [](const TestResult &r) {
             return if_compression(r, r.apparent.poisson);
           },
           false},
          {"crack_initiation_MPa",
           "CI MPa",
           [](const TestResult &r) {
             return r.crack_initiation ?
                      std::optional<double>(*r.crack_initiation * 1e-6) :
                      std::nullopt;
           },
           true},
          {"crack_damage_MPa",
           "CD MPa",
           [](const TestResult &r) {
             return r.crack_damage ?
                      std::optional<double>(*r.crack_damage * 1e-6) :
                      std::nullopt;
           },
           true},
          {"tensile_cracked_points",
           "tensile points",
           [](const TestResult &r) {
             return std::optional<double>(r.tensile_cracks);
           },
           false},
          {"shear_cracked_points",
           "shear points",
           [](const TestResult &r) {
             return std::optional<double>(r.shear_cracks);
           },
           false},
          {"crack_length_tensile_mm",
           "tensile cracks mm",
           [](const TestResult &r) { return crack_length(r, 0); },
           false},
          {"crack_length_shear_mm",
           "shear cracks mm",
           [](const TestResult &r) { return crack_length(r, 1); },
           false},
          {"crack_length_mixed_mm",
           "mixed cracks mm",
           [](const TestResult &r) { return crack_length(r, 2); },
           false}};
        return all;
      }

      std::string
      number(const double v, const int digits = 5)
      {
        std::ostringstream s;
        s << std::setprecision(digits) << v;
        return s.str();
      }

      std::string
      csv_field(const std::string &text)
      {
        return text.find_first_of(",\"") == std::string::npos ?
                 text :
                 "\"" + text + "\"";
      }

      std::string
      json_string(const std::string &text)
      {
        std::string quoted = "\"";
        for (const char c : text)
          {
            if (c == '"' || c == '\\')
              quoted += '\\';
            quoted += c;
          }
        return quoted + "\"";
      }

      std::string
      kind_name(const Kind kind)
      {
        return kind == Kind::ucs     ? "ucs" :
               kind == Kind::biaxial ? "biaxial" :
                                       "brazilian";
      }

      /// One mesh sequence: a test (and a value of the second entry) over
      /// the first entry's values, coarse to fine.
      struct Sequence
      {
        std::string                     test, second_value;
        std::vector<double>             h;
        std::vector<std::string>        levels;
        std::vector<const TestResult *> results;
      };

      std::vector<Sequence>
      sequences(const StudyParameters         &study,
                const std::vector<CaseResult> &results)
      {
        std::vector<Sequence> all;
        if (study.refinement == Refinement::none)
          return all;
        std::map<std::pair<std::string, std::string>, Sequence> by_key;
        std::vector<std::pair<std::string, std::string>>        order;
        for (const auto &c : results)
          for (const auto &t : c.tests)
            {
              const std::string second =
                c.the_case.values.size() > 1 ? c.the_case.values[1] : "";
              const auto key = std::make_pair(t.test.name, second);
              if (by_key.count(key) == 0)
                {
                  order.push_back(key);
                  by_key[key] = Sequence{t.test.name, second, {}, {}, {}};
                }
              const double v = std::stod(c.the_case.values[0]);
              auto        &s = by_key[key];
              s.h.push_back(study.refinement == Refinement::resolution ? 1 / v :
                                                                         v);
              s.levels.push_back(c.the_case.values[0]);
              s.results.push_back(&t);
            }
        for (const auto &key : order)
          {
            Sequence                 &s = by_key[key];
            std::vector<unsigned int> index(s.h.size());
            for (unsigned int i = 0; i < index.size(); ++i)
              index[i] = i;
            std::sort(index.begin(), index.end(), [&](auto a, auto b) {
              return s.h[a] > s.h[b];
            });
            Sequence sorted{s.test, s.second_value, {}, {}, {}};
            for (const auto i : index)
              {
                sorted.h.push_back(s.h[i]);
                sorted.levels.push_back(s.levels[i]);
                sorted.results.push_back(s.results[i]);
              }
            all.push_back(sorted);
          }
        return all;
      }

      /// The property along the sequence, if every level measured it.
      std::optional<SequenceAnalysis>
      analyse(const Sequence &s, const Property &p, std::vector<double> &values)
      {
        values.clear();
        for (const auto *r : s.results)
          {
            const auto v = p.value(*r);
            if (!v)
              return std::nullopt;
            values.push_back(*v);
          }
        if (values.size() < 2)
          return std::nullopt;
        return analyse_sequence(s.h, values);
      }
    } // namespace

    void
    write_results_csv(std::ostream                  &out,
                      const StudyParameters         &study,
                      const std::vector<CaseResult> &results)
    {
      out << "case";
      for (const auto &v : study.variations)
        out << "," << csv_field(v.name);
      out << ",test,kind,confining_stress_MPa,peak_found";
      for (const auto &p : properties())
        out << "," << p.column;
      out << ",wall_time_s\n";
      for (const auto &c : results)
        for (const auto &t : c.tests)
          {
            out << c.the_case.label;
            for (const auto &v : c.the_case.values)
              out << "," << csv_field(v);
            out << "," << t.test.name << "," << kind_name(t.test.kind) << ","
                << number(t.test.confining_stress * 1e-6) << ","
                << (t.peak_found ? 1 : 0);
            for (const auto &p : properties())
              {
                const auto v = p.value(t);
                out << "," << (v ? number(*v, 9) : "");
              }
            out << "," << number(c.wall_time, 6) << "\n";
          }
    }

    void
    write_results_json(std::ostream                  &out,
                       const StudyParameters         &study,
                       const std::vector<CaseResult> &results)
    {
      out << "{\n  \"base_file\": " << json_string(study.base_file)
          << ",\n  \"entries\": [";
      for (unsigned int i = 0; i < study.variations.size(); ++i)
        out << (i ? ", " : "") << json_string(study.variations[i].name);
      out << "],\n  \"rows\": [";
      bool first_row = true;
      for (const auto &c : results)
        for (const auto &t : c.tests)
          {
            out << (first_row ? "" : ",")
                << "\n    {\"case\": " << json_string(c.the_case.label)
                << ", \"values\": [";
            first_row = false;
            for (unsigned int i = 0; i < c.the_case.values.size(); ++i)
              out << (i ? ", " : "") << json_string(c.the_case.values[i]);
            out << "], \"test\": " << json_string(t.test.name)
                << ", \"kind\": " << json_string(kind_name(t.test.kind))
                << ", \"peak_found\": " << (t.peak_found ? "true" : "false");
            for (const auto &p : properties())
              {
                const auto v = p.value(t);
                out << ", \"" << p.column
                    << "\": " << (v ? number(*v, 9) : "null");
              }
            out << ", \"wall_time_s\": " << number(c.wall_time, 6) << "}";
          }
      out << "\n  ],\n  \"mesh_sequences\": [";
      bool first = true;
      for (const auto &s : sequences(study, results))
        for (const auto &p : properties())
          {
            if (!p.sequence)
              continue;
            std::vector<double> values;
            const auto          a = analyse(s, p, values);
            if (!a)
              continue;
            out << (first ? "" : ",")
                << "\n    {\"test\": " << json_string(s.test)
                << ", \"second_value\": " << json_string(s.second_value)
                << ", \"property\": \"" << p.column << "\", \"levels\": [";
            first = false;
            for (unsigned int i = 0; i < s.levels.size(); ++i)
              out << (i ? ", " : "") << json_string(s.levels[i]);
            out << "], \"values\": [";
            for (unsigned int i = 0; i < values.size(); ++i)
              out << (i ? ", " : "") << number(values[i], 9);
            out << "], \"relative_changes\": [";
            for (unsigned int i = 0; i < a->relative_changes.size(); ++i)
              out << (i ? ", " : "") << number(a->relative_changes[i], 6);
            out << "], \"monotone\": " << (a->monotone ? "true" : "false")
                << ", \"order\": " << (a->order ? number(*a->order) : "null")
                << ", \"richardson\": "
                << (a->extrapolated ? number(*a->extrapolated, 9) : "null")
                << "}";
          }
      out << "\n  ]\n}\n";
    }

    void
    write_report(std::ostream                  &out,
                 const StudyParameters         &study,
                 const std::string             &study_file,
                 const std::vector<CaseResult> &results)
    {
      out << "# Study " << study_file << "\n\nBase: `" << study.base_file
          << "` (run as `grainczm " << (study.base_is_suite ? "suite" : "run")
          << "`). Varied:\n\n";
      for (const auto &v : study.variations)
        {
          out << "- " << v.name << ":";
          for (const auto &value : v.values)
            out << " " << value << (&value != &v.values.back() ? "," : "");
          out << "\n";
        }
      out << "\n"
          << results.size() << " cases; plots in study.png; every "
          << "number in results.csv and results.json. Empty: not measured "
          << "(no peak).\n";

      std::vector<std::string> tests;
      for (const auto &c : results)
        for (const auto &t : c.tests)
          if (std::find(tests.begin(), tests.end(), t.test.name) == tests.end())
            tests.push_back(t.test.name);
      for (const auto &name : tests)
        {
          // The properties this test measured in some case (a disc has no
          // E, CI or CD).
          std::vector<const Property *> shown;
          for (const auto &p : properties())
            for (const auto &c : results)
              for (const auto &t : c.tests)
                if (t.test.name == name && p.value(t) &&
                    (shown.empty() || shown.back() != &p))
                  shown.push_back(&p);
          out << "\n## " << name << "\n\n|";
          for (const auto &v : study.variations)
            out << " " << v.name << " |";
          for (const auto *p : shown)
            out << " " << p->title << " |";
          out << " wall time s |\n|";
          for (unsigned int i = 0;
               i < study.variations.size() + shown.size() + 1;
               ++i)
            out << "---|";
          out << "\n";
          for (const auto &c : results)
            for (const auto &t : c.tests)
              {
                if (t.test.name != name)
                  continue;
                out << "|";
                for (const auto &v : c.the_case.values)
                  out << " " << v << " |";
                for (const auto *p : shown)
                  {
                    const auto v = p->value(t);
                    out << " " << (v ? number(*v, 4) : "") << " |";
                  }
                out << " " << number(c.wall_time, 4) << " |\n";
              }
        }

      const auto all = sequences(study, results);
      if (all.empty())
        return;
      out << "\n## Mesh sequence\n\nThe levels run from coarse to fine ("
          << study.variations[0].name << " "
          << (study.refinement == Refinement::resolution ?
                "grows; the element size h is taken as 1 / the value" :
                "falls; the element size h is the value")
          << "). Change: between successive levels, in % of the coarser. "
             "Order p and Richardson estimate f* of f = f* + C h^p from "
             "the three finest levels, where their changes have one sign "
             "and shrink.\n";
      for (const auto &s : all)
        {
          out << "\n### " << s.test
              << (s.second_value.empty() ?
                    "" :
                    ", " + study.variations[1].name + " = " + s.second_value)
              << "\n\n| property |";
          for (const auto &level : s.levels)
            out << " " << level << " |";
          out << " changes % | monotone | order p | Richardson f* |\n|---|";
          for (unsigned int i = 0; i < s.levels.size() + 4; ++i)
            out << "---|";
          out << "\n";
          for (const auto &p : properties())
            {
              if (!p.sequence)
                continue;
              std::vector<double> values;
              const auto          a = analyse(s, p, values);
              if (!a)
                continue;
              out << "| " << p.title << " |";
              for (const double v : values)
                out << " " << number(v, 4) << " |";
              out << " ";
              for (unsigned int i = 0; i < a->relative_changes.size(); ++i)
                out << (i ? " / " : "")
                    << number(100 * a->relative_changes[i], 3);
              out << " | "
                  << (values.size() < 3 ? "" :
                      a->monotone       ? "yes" :
                                          "no")
                  << " | " << (a->order ? number(*a->order, 3) : "") << " | "
                  << (a->extrapolated ? number(*a->extrapolated, 4) : "")
                  << " |\n";
            }
        }
    }
  } // namespace Study
} // namespace grainczm
