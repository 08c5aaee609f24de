#pragma once
// The fixture's top layer: includes nothing.
