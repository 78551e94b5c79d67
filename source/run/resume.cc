#include <grainczm/base/exceptions.h>
#include <grainczm/run/resume.h>

#include <array>
#include <map>
#include <sstream>
#include <vector>

namespace grainczm
{
  namespace Run
  {
    namespace
    {
      /// Section/entry -> value, from ParameterHandler's ShortPRM text.
      std::map<std::string, std::string>
      parameter_entries(const std::string &text)
      {
        const auto trimmed = [](const std::string &text) {
          const auto first = text.find_first_not_of(' ');
          if (first == std::string::npos)
            return std::string();
          return text.substr(first, text.find_last_not_of(' ') - first + 1);
        };
        std::map<std::string, std::string> entries;
        std::vector<std::string>           sections;
        std::istringstream                 in(text);
        std::string                        line;
        while (std::getline(in, line))
          {
            line = trimmed(line);
            if (line.rfind("subsection ", 0) == 0)
              sections.push_back(trimmed(line.substr(11)));
            else if (line == "end" && !sections.empty())
              sections.pop_back();
            else if (line.rfind("set ", 0) == 0 &&
                     line.find('=') != std::string::npos)
              {
                std::string key;
                for (const auto &section : sections)
                  key += section + "/";
                const auto equals = line.find('=');
                entries[key + trimmed(line.substr(4, equals - 4))] =
                  trimmed(line.substr(equals + 1));
              }
          }
        return entries;
      }
    } // namespace

    std::string
    path_text(dealii::ParameterHandler &prm)
    {
      // (subsection, entry, the fixed value); Suite/Resume too, since a
      // suite's tests include the suite file.
      const std::vector<std::array<std::string, 3>> free = {
        {"Run", "Maximum steps", "0"},
        {"Run", "Checkpoint every (stages)", "0"},
        {"Run", "Resume", "false"},
        {"Run", "Progress", "auto"},
        {"Run", "Progress interval (s)", "10"},
        {"Run", "Output directory", "."},
        {"Suite", "Resume", "false"}};
      std::vector<std::string> kept;
      for (const auto &[section, name, value] : free)
        {
          prm.enter_subsection(section);
          kept.push_back(prm.get(name));
          prm.set(name, value);
          prm.leave_subsection();
        }
      std::ostringstream text;
      prm.print_parameters(text, dealii::ParameterHandler::ShortPRM);
      for (unsigned int i = 0; i < free.size(); ++i)
        {
          prm.enter_subsection(free[i][0]);
          prm.set(free[i][1], kept[i]);
          prm.leave_subsection();
        }
      return text.str();
    }

    std::string
    parameter_difference(const std::string &checkpoint,
                         const std::string &current,
                         const std::string &defaults)
    {
      const auto then    = parameter_entries(checkpoint),
                 now     = parameter_entries(current),
                 initial = parameter_entries(defaults);
      for (const auto &[key, value] : then)
        {
          const auto found = now.find(key);
          if (found == now.end())
            return key + " (the checkpoint's: '" + value +
                   "') is no parameter of this version";
          if (found->second != value)
            return key + " = '" + found->second + "' (the checkpoint's: '" +
                   value + "')";
        }
      for (const auto &[key, value] : now)
        if (then.count(key) == 0)
          {
            const auto found = initial.find(key);
            if (found == initial.end() || found->second != value)
              return key + " = '" + value +
                     "', a parameter the checkpoint's version did not have, "
                     "not at its default";
          }
      return "";
    }

    void
    check_resumable(const Output::RunRecord     &record,
                    const std::string           &path_text,
                    const std::string           &defaults,
                    const std::filesystem::path &out)
    {
      const std::string difference =
        parameter_difference(record.parameters, path_text, defaults);
      if (!difference.empty())
        throw InputError(
          "Run/Resume: the checkpoint in '" + out.string() +
          "' was written with other parameters; the first that differs: " +
          difference +
          ". Resume with the checkpoint's parameters (only Run/Maximum "
          "steps, Run/Checkpoint every (stages), Run/Resume, Run/Progress, "
          "Run/Progress interval (s) and Suite/Resume may change), or "
          "start anew without Resume.");
      if (record.finished)
        throw InputError("Run/Resume: the run in '" + out.string() +
                         "' ended at stage (explicit) or step (implicit) " +
                         std::to_string(record.stage) +
                         "; there is nothing to resume.");
    }
  } // namespace Run
} // namespace grainczm
