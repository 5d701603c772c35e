#pragma once

namespace lander::worlds::materials {

// names of the standard materials (AddStandardMaterials): the generators pick from these
inline constexpr char kGround[] = "ground";
inline constexpr char kConcrete[] = "concrete";
inline constexpr char kSlab[] = "slab";
inline constexpr char kBrick[] = "brick";
inline constexpr char kRubble[] = "rubble";
inline constexpr char kAsphalt[] = "asphalt";
inline constexpr char kRubber[] = "rubber";
inline constexpr char kBark[] = "bark";
inline constexpr char kFoliage[] = "foliage";
inline constexpr char kPole[] = "pole";
inline constexpr char kImported[] = "imported";
inline constexpr const char* kCarPaints[] = {"paint_red", "paint_blue", "paint_white", "paint_grey",
                                             "paint_green"};

}  // namespace lander::worlds::materials
