#include <eunoe/dem/contact/contact_lists.h>

namespace eunoe::dem
{
RecordTable RecordTable::select(const std::vector<unsigned int> &keep) const
{
  RecordTable out;
  out.offset.reserve(keep.size() + 1);
  for (const unsigned int k : keep)
  {
    out.rec.insert(out.rec.end(), rec.begin() + offset[k], rec.begin() + offset[k + 1]);
    out.offset.push_back(out.rec.size());
  }
  return out;
}
} // namespace eunoe::dem
