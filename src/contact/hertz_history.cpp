#include "contact/hertz_history.hpp"
