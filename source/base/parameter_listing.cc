#include <grainczm/base/parameter_listing.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <sstream>

namespace grainczm
{
  namespace
  {
    void
    print_comment(const std::string &text,
                  const std::string &indent,
                  std::ostream      &out)
    {
      std::istringstream words(text);
      std::string        word, line;
      while (words >> word)
        {
          if (!line.empty() &&
              indent.size() + 2 + line.size() + 1 + word.size() > 79)
            {
              out << indent << "# " << line << '\n';
              line.clear();
            }
          line += (line.empty() ? "" : " ") + word;
        }
      if (!line.empty())
        out << indent << "# " << line << '\n';
    }

    void
    print_tree(const boost::property_tree::ptree &tree,
               const std::string                 &indent,
               std::ostream                      &out)
    {
      // Entries first, then subsections, as deal.II's own listings do.
      for (const auto &[name, child] : tree)
        if (child.get_optional<std::string>("default_value"))
          {
            print_comment(child.get<std::string>("documentation", ""),
                          indent,
                          out);
            print_comment("Allowed: " +
                            child.get<std::string>("pattern_description", ""),
                          indent,
                          out);
            out << indent << "set " << name << " = "
                << child.get<std::string>("default_value") << "\n\n";
          }
      for (const auto &[name, child] : tree)
        if (!child.get_optional<std::string>("default_value"))
          {
            out << indent << "subsection " << name << '\n';
            print_tree(child, indent + "  ", out);
            out << indent << "end\n\n";
          }
    }
  } // namespace

  void
  print_parameter_listing(const dealii::ParameterHandler &prm,
                          std::ostream                   &out)
  {
    std::stringstream json;
    prm.print_parameters(json, dealii::ParameterHandler::JSON);
    boost::property_tree::ptree tree;
    boost::property_tree::read_json(json, tree);
    print_tree(tree, "", out);
  }
} // namespace grainczm
