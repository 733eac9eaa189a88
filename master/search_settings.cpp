#include "master/search_settings.h"

#include <utility>

#include "master/algorithm.h"

namespace bipedevo {

SearchSettingsSet::SearchSettingsSet() {
  for (const AlgorithmKind& kind : algorithm_kinds()) {
    if (kind.settings) by_search_[kind.name] = kind.settings();
  }
}

SearchSettingsSet::SearchSettingsSet(const SearchSettingsSet& other) {
  for (const auto& [name, settings] : other.by_search_) by_search_[name] = settings->clone();
}

SearchSettingsSet& SearchSettingsSet::operator=(const SearchSettingsSet& other) {
  if (this != &other) *this = SearchSettingsSet(other);
  return *this;
}

const SearchSettings* SearchSettingsSet::find(const std::string& search) const {
  const auto it = by_search_.find(search);
  return it == by_search_.end() ? nullptr : it->second.get();
}

SearchSettings* SearchSettingsSet::find(const std::string& search) {
  return const_cast<SearchSettings*>(std::as_const(*this).find(search));
}

}  // namespace bipedevo
