// placeholder until the geometry helper lands
#include "dcshape/model/cubic.h"
