#include "cube_probe.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "passes/linear_sampler.hpp"
#include "prism/try.hpp"
#include "vk/commands.hpp"
#include "vk/compute_program.hpp"

namespace prism::test {

std::vector<glm::vec3> randomUnitDirections(int count, uint32_t seed) {
  std::mt19937 random(seed);
  std::normal_distribution<float> normal;
  std::vector<glm::vec3> directions;
  while (int(directions.size()) < count) {
    const glm::vec3 d(normal(random), normal(random), normal(random));
    if (glm::length(d) > 1e-3f) directions.push_back(glm::normalize(d));
  }
  return directions;
}

Result<std::vector<glm::vec4>> sampleCube(vk::ContextState& state, const vk::Image& cube,
                                          const std::vector<glm::vec3>& directions) {
  const VkDescriptorType bindings[] = {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                       VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};
  PRISM_TRY_ASSIGN(
      const vk::ComputeProgram program,
      vk::ComputeProgram::create(state, "cube_probe.comp", bindings, sizeof(uint32_t), "test.cube_probe"));
  PRISM_TRY_ASSIGN(const vk::Sampler sampler,
                   passes::createLinearSampler(state, false, "test.cube_probe.sampler"));
  PRISM_TRY_ASSIGN(const vk::ImageView view,
                   vk::createImageView(state, cube, "test.cube_probe.view",
                                       {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 6}, VK_IMAGE_VIEW_TYPE_CUBE));
  const VkDeviceSize bytes = directions.size() * sizeof(glm::vec4);
  PRISM_TRY_ASSIGN(
      vk::Buffer input,
      vk::createBuffer(state, {bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUsage::Upload},
                       "test.cube_probe.directions"));
  PRISM_TRY_ASSIGN(
      vk::Buffer output,
      vk::createBuffer(state, {bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUsage::Readback},
                       "test.cube_probe.samples"));
  std::vector<glm::vec4> padded;
  for (const glm::vec3& d : directions) padded.emplace_back(d, 0.0f);
  std::memcpy(input.mapped(), padded.data(), bytes);
  const auto count = uint32_t(directions.size());
  PRISM_TRY(vk::submitOneShot(state, "test.cube_probe", [&](VkCommandBuffer commands) {
    program.bind(commands,
                 vk::PushDescriptors()
                     .sampledImage(0, view.get(), sampler.get())
                     .storageBuffer(1, input.get())
                     .storageBuffer(2, output.get()),
                 &count);
    program.dispatch(commands, vk::groupsFor(count, 64), 1, 1);
    vk::memoryBarrier(state, commands, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                      VK_ACCESS_2_HOST_READ_BIT);
  }));
  std::vector<glm::vec4> samples(directions.size());
  std::memcpy(samples.data(), output.mapped(), bytes);
  return samples;
}

float worstDirectionError(const std::vector<glm::vec3>& directions, const std::vector<glm::vec4>& samples) {
  float worst = 0.0f;
  for (size_t i = 0; i < directions.size(); ++i) {
    const glm::vec3 got = glm::normalize(glm::vec3(samples[i]));
    worst = std::max(worst, std::acos(std::clamp(glm::dot(got, directions[i]), -1.0f, 1.0f)));
  }
  return worst;
}

}  // namespace prism::test
