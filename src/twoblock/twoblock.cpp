// Placeholder translation unit; the two-block issue replaces it.
namespace vibro::twoblock {}
