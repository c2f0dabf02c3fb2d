#include "convert/lammps_dump.hpp"

#include <hdf5.h>

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <vector>

#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/h5_handle.hpp"
#include "io/h5_reader.hpp"

namespace vibro::convert {

namespace {

// Per-particle static data of one particles group; files written before species and id
// existed hold free grains only, numbered in file order.
struct GroupStatics {
  std::vector<double> radius;
  std::vector<std::int64_t> species, id;
};

GroupStatics group_statics(const std::string& h5_path, const std::string& group) {
  GroupStatics g;
  g.radius = io::read_particle_property(h5_path, "radius", group);
  const std::string base = "/particles/" + group + "/";
  if (io::has_object(h5_path, base + "species") && io::has_object(h5_path, base + "id")) {
    g.species = io::read_particle_integers(h5_path, "species", group);
    g.id = io::read_particle_integers(h5_path, "id", group);
  } else {
    g.species.assign(g.radius.size(), 1);
    g.id.resize(g.radius.size());
    for (std::size_t i = 0; i < g.id.size(); ++i) g.id[i] = static_cast<std::int64_t>(i) + 1;
  }
  if (g.species.size() != g.radius.size() || g.id.size() != g.radius.size()) {
    throw InputError("HDF5 file '" + h5_path + "': " + base + "species/id/radius differ in length");
  }
  return g;
}

std::string xml_escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

std::vector<std::string> trajectory_groups(const std::string& h5_path) {
  std::vector<std::string> names;
  if (!io::has_object(h5_path, "/particles")) return names;
  io::h5::silence_error_printing();
  const io::h5::Handle file(
      io::h5::check<InputError>(H5Fopen(h5_path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), h5_path,
                                "open"),
      H5Fclose);
  auto collect = [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
    static_cast<std::vector<std::string>*>(out)->emplace_back(name);
    return 0;
  };
  std::vector<std::string> children;
  io::h5::check<InputError>(H5Literate_by_name(file.get(), "/particles", H5_INDEX_NAME, H5_ITER_INC,
                                               nullptr, collect, &children, H5P_DEFAULT),
                            h5_path, "list /particles");
  for (const auto& child : children) {
    if (child != "snapshots" &&
        io::has_object(h5_path, "/particles/" + child + "/position/value")) {
      names.push_back(child);
    }
  }
  return names;
}

std::int64_t write_lammps_dump(const std::string& h5_path, const std::string& dump_path,
                               double t_min, double t_max, DumpSource source) {
  std::vector<std::string> groups;
  if (source == DumpSource::kSnapshots) {
    if (!io::has_object(h5_path, "/particles/snapshots/position/value")) {
      throw InputError("HDF5 file '" + h5_path +
                       "' has no snapshots (/particles/snapshots): its "
                       "run's config sets no output.snapshots; dump its trajectory (every "
                       "particle, vane and lid included) without --snapshots");
    }
    groups = {"snapshots"};
  } else {
    groups = trajectory_groups(h5_path);
    if (groups.empty()) {
      throw InputError("HDF5 file '" + h5_path +
                       "' has no trajectory (/particles/<group>/"
                       "position): its run's config sets output.trajectory: false");
    }
  }
  // Frames are sampled together: every group shares the first group's steps and times.
  const auto steps = io::read_frame_steps(h5_path, "position", groups[0]);
  const auto times = io::read_frame_times(h5_path, "position", groups[0]);
  std::vector<GroupStatics> statics;
  std::size_t total = 0;
  for (const auto& g : groups) {
    statics.push_back(group_statics(h5_path, g));
    total += statics.back().radius.size();
    if (io::frame_count(h5_path, "position", g) != static_cast<std::int64_t>(steps.size())) {
      throw InputError("HDF5 file '" + h5_path + "': /particles/" + g + " has " +
                       std::to_string(io::frame_count(h5_path, "position", g)) +
                       " frames, /particles/" + groups[0] + " " + std::to_string(steps.size()));
    }
  }
  // Rows in id order: the order of the engine's particles, the same in every frame and file.
  struct Row {
    std::int64_t id, type;
    double radius;
    std::size_t group, index;
  };
  std::vector<Row> rows;
  rows.reserve(total);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for (std::size_t i = 0; i < statics[g].radius.size(); ++i) {
      rows.push_back({statics[g].id[i], statics[g].species[i], statics[g].radius[i], g, i});
    }
  }
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.id < b.id; });

  io::AtomicOutputFile out(dump_path);
  auto& s = out.stream();
  s << std::setprecision(17);
  std::int64_t written = 0;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    if (times[k] < t_min || times[k] > t_max) continue;
    std::vector<std::vector<Vec3>> x, v, w;
    for (const auto& g : groups) {
      const auto frame = static_cast<std::int64_t>(k);
      x.push_back(io::read_frame(h5_path, "position", frame, g));
      v.push_back(io::read_frame(h5_path, "velocity", frame, g));
      w.push_back(io::read_frame(h5_path, "angular_velocity", frame, g));
    }
    Vec3 lo = Vec3::Constant(0.0), hi = lo;
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const Vec3& p = x[rows[r].group][rows[r].index];
      const Vec3 lo_r = p - Vec3::Constant(rows[r].radius),
                 hi_r = p + Vec3::Constant(rows[r].radius);
      lo = r == 0 ? lo_r : lo.cwiseMin(lo_r);
      hi = r == 0 ? hi_r : hi.cwiseMax(hi_r);
    }
    s << "ITEM: TIMESTEP\n"
      << steps[k] << "\nITEM: TIME\n"
      << times[k] << "\nITEM: NUMBER OF ATOMS\n"
      << rows.size() << "\nITEM: BOX BOUNDS ff ff ff\n"
      << lo.x() << ' ' << hi.x() << '\n'
      << lo.y() << ' ' << hi.y() << '\n'
      << lo.z() << ' ' << hi.z()
      << "\nITEM: ATOMS id type radius x y z vx vy vz omegax omegay omegaz\n";
    for (const Row& row : rows) {
      const Vec3& p = x[row.group][row.index];
      const Vec3& u = v[row.group][row.index];
      const Vec3& o = w[row.group][row.index];
      s << row.id << ' ' << row.type << ' ' << row.radius << ' ' << p.x() << ' ' << p.y() << ' '
        << p.z() << ' ' << u.x() << ' ' << u.y() << ' ' << u.z() << ' ' << o.x() << ' ' << o.y()
        << ' ' << o.z() << '\n';
    }
    ++written;
  }
  out.commit();
  return written;
}

std::string xdmf_reference(const std::string& h5_path, const std::string& xdmf_path) {
  namespace fs = std::filesystem;
  const fs::path h5 = fs::weakly_canonical(fs::absolute(h5_path));
  const fs::path folder = fs::weakly_canonical(fs::absolute(xdmf_path)).parent_path();
  const fs::path relative = h5.lexically_relative(folder);
  return relative.empty() ? h5.generic_string() : relative.generic_string();
}

void write_xdmf_sidecar(const std::string& h5_path, const std::string& xdmf_path) {
  std::vector<std::string> groups = trajectory_groups(h5_path);
  if (io::has_object(h5_path, "/particles/snapshots/position/value")) groups.push_back("snapshots");
  if (groups.empty()) {
    throw InputError("HDF5 file '" + h5_path +
                     "' has no trajectory (/particles/<group>/position) "
                     "and no snapshots (/particles/snapshots) to describe");
  }
  const std::string h5_name = xml_escaped(xdmf_reference(h5_path, xdmf_path));
  io::AtomicOutputFile out(xdmf_path);
  auto& s = out.stream();
  s << std::setprecision(17);
  s << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"2.0\">\n <Domain>\n";
  for (const std::string& group : groups) {
    const std::int64_t frames = io::frame_count(h5_path, "position", group);
    const auto times = io::read_frame_times(h5_path, "position", group);
    const std::string base = h5_name + ":/particles/" + group + "/";
    const std::size_t n = io::read_particle_property(h5_path, "radius", group).size();
    const bool has_species = io::has_object(h5_path, "/particles/" + group + "/species");
    auto slab = [&](const std::string& element, std::int64_t k, int components) {
      std::ostringstream o;
      o << "     <DataItem ItemType=\"HyperSlab\" Dimensions=\"" << n << ' ' << components
        << "\" Type=\"HyperSlab\">\n"
        << "      <DataItem Dimensions=\"3 3\" Format=\"XML\">" << k << " 0 0 1 1 1 1 " << n << ' '
        << components << "</DataItem>\n"
        << "      <DataItem Dimensions=\"" << frames << ' ' << n << ' ' << components
        << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << base << element
        << "/value</DataItem>\n     </DataItem>\n";
      return o.str();
    };
    auto fixed = [&](const char* name, const char* type) {
      std::ostringstream o;
      o << "    <Attribute Name=\"" << name << "\" AttributeType=\"Scalar\" Center=\"Node\">\n"
        << "     <DataItem Dimensions=\"" << n << "\" NumberType=\"" << type
        << "\" Precision=\"8\" Format=\"HDF\">" << base << name << "</DataItem>\n"
        << "    </Attribute>\n";
      return o.str();
    };
    s << "  <Grid Name=\"" << group << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::int64_t k = 0; k < frames; ++k) {
      s << "   <Grid Name=\"" << group << ' ' << k << "\" GridType=\"Uniform\">\n"
        << "    <Time Value=\"" << times[static_cast<std::size_t>(k)] << "\"/>\n"
        << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\"/>\n"
        << "    <Geometry GeometryType=\"XYZ\">\n"
        << slab("position", k, 3) << "    </Geometry>\n"
        << "    <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">\n"
        << slab("velocity", k, 3) << "    </Attribute>\n"
        << "    <Attribute Name=\"angular_velocity\" AttributeType=\"Vector\" Center=\"Node\">\n"
        << slab("angular_velocity", k, 3) << "    </Attribute>\n"
        << fixed("radius", "Float");
      if (has_species) s << fixed("species", "Int") << fixed("id", "Int");
      // -1: a free grain; k >= 0: a member of body k (names in the dataset's attribute).
      if (group == "snapshots") s << fixed("body", "Int");
      s << "   </Grid>\n";
    }
    s << "  </Grid>\n";
  }
  s << " </Domain>\n</Xdmf>\n";
  out.commit();
}

}  // namespace vibro::convert
