#include "dcshape/model/junctions.h"
