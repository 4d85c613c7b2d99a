// SPDX-License-Identifier: MIT
//
// A minimal Vulkan host for illum's exported SPIR-V: no window, no illum code linked. It loads
// DIR/<program>.vert.spv and .frag.spv as exported by
//   illum export-shaders --target vulkan --lights N --out DIR
// draws examples/common/scene.h's sphere with the first N lights into an offscreen image (on
// Mesa's lavapipe here, any Vulkan 1.1 device elsewhere) and writes one PNG.
//   vulkan_host DIR PROGRAM N OUT.png
// Read top to bottom: init (device, images, buffers, pipeline), frame (record, submit, read
// back), cleanup. Errors end the program: a sample, not a library.
#include <stb/stb_image_write.h>
#include <vulkan/vulkan.h>

#include <stdio.h>
#include <string.h>

#include "../common/scene.h"

#define CHECK(call)                                                                  \
  do {                                                                               \
    const VkResult result_ = (call);                                                 \
    if (result_ != VK_SUCCESS) {                                                     \
      fprintf(stderr, "vulkan_host: %s failed: VkResult %d\n", #call, (int)result_); \
      exit(1);                                                                       \
    }                                                                                \
  } while (0)

// The uniform block IllumUniforms (set 0, binding 0) of the exported sources, std140, as the
// C struct illum writes beside them (illum_uniforms.h), for up to SCENE_MAX_LIGHTS lights.
#define ILLUM_LIGHT_COUNT SCENE_MAX_LIGHTS
#include "illum_uniforms.h"

static VkDevice device;
static VkPhysicalDeviceMemoryProperties memoryTypes;

static uint32_t memoryType(uint32_t allowed, VkMemoryPropertyFlags wanted) {
  for (uint32_t i = 0; i < memoryTypes.memoryTypeCount; ++i)
    if ((allowed & (1u << i)) && (memoryTypes.memoryTypes[i].propertyFlags & wanted) == wanted)
      return i;
  fprintf(stderr, "vulkan_host: no suitable memory type\n");
  exit(1);
}

static VkDeviceMemory allocate(VkMemoryRequirements needs, VkMemoryPropertyFlags wanted) {
  const VkMemoryAllocateInfo info = {VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO, NULL, needs.size,
                                     memoryType(needs.memoryTypeBits, wanted)};
  VkDeviceMemory memory;
  CHECK(vkAllocateMemory(device, &info, NULL, &memory));
  return memory;
}

// A host-visible buffer holding `bytes` (or uninitialised when data is NULL).
static VkBuffer makeBuffer(VkBufferUsageFlags usage, VkDeviceSize size, const void* data,
                           VkDeviceMemory* memory) {
  const VkBufferCreateInfo info = {VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO,
                                   NULL,
                                   0,
                                   size,
                                   usage,
                                   VK_SHARING_MODE_EXCLUSIVE,
                                   0,
                                   NULL};
  VkBuffer buffer;
  CHECK(vkCreateBuffer(device, &info, NULL, &buffer));
  VkMemoryRequirements needs;
  vkGetBufferMemoryRequirements(device, buffer, &needs);
  *memory =
      allocate(needs, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  CHECK(vkBindBufferMemory(device, buffer, *memory, 0));
  if (data) {
    void* mapped;
    CHECK(vkMapMemory(device, *memory, 0, size, 0, &mapped));
    memcpy(mapped, data, (size_t)size);
    vkUnmapMemory(device, *memory);
  }
  return buffer;
}

static VkImage makeImage(VkFormat format, VkImageUsageFlags usage, VkDeviceMemory* memory) {
  const VkImageCreateInfo info = {VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO,
                                  NULL,
                                  0,
                                  VK_IMAGE_TYPE_2D,
                                  format,
                                  {SCENE_WIDTH, SCENE_HEIGHT, 1},
                                  1,
                                  1,
                                  VK_SAMPLE_COUNT_1_BIT,
                                  VK_IMAGE_TILING_OPTIMAL,
                                  usage,
                                  VK_SHARING_MODE_EXCLUSIVE,
                                  0,
                                  NULL,
                                  VK_IMAGE_LAYOUT_UNDEFINED};
  VkImage image;
  CHECK(vkCreateImage(device, &info, NULL, &image));
  VkMemoryRequirements needs;
  vkGetImageMemoryRequirements(device, image, &needs);
  *memory = allocate(needs, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  CHECK(vkBindImageMemory(device, image, *memory, 0));
  return image;
}

static VkImageView makeView(VkImage image, VkFormat format, VkImageAspectFlags aspect) {
  const VkImageViewCreateInfo info = {VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
                                      NULL,
                                      0,
                                      image,
                                      VK_IMAGE_VIEW_TYPE_2D,
                                      format,
                                      {0, 0, 0, 0},
                                      {aspect, 0, 1, 0, 1}};
  VkImageView view;
  CHECK(vkCreateImageView(device, &info, NULL, &view));
  return view;
}

static VkShaderModule loadSpirv(const char* dir, const char* program, const char* stage) {
  char path[4096];
  snprintf(path, sizeof path, "%s/%s.%s.spv", dir, program, stage);
  FILE* file = fopen(path, "rb");
  if (!file) {
    fprintf(stderr, "vulkan_host: cannot read %s\n", path);
    exit(1);
  }
  fseek(file, 0, SEEK_END);
  const size_t size = (size_t)ftell(file);
  fseek(file, 0, SEEK_SET);
  uint32_t* code = (uint32_t*)malloc(size);
  const size_t read = fread(code, 1, size, file);
  fclose(file);
  const VkShaderModuleCreateInfo info = {VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO, NULL, 0, read,
                                         code};
  VkShaderModule module;
  CHECK(vkCreateShaderModule(device, &info, NULL, &module));
  free(code);
  return module;
}

int main(int argc, char** argv) {
  if (argc != 5) {
    fprintf(stderr, "usage: vulkan_host SHADER_DIR PROGRAM LIGHTS OUT.png\n");
    return 2;
  }
  const int lights = atoi(argv[3]);

  // --- init: instance, the first device, a graphics queue.
  const VkApplicationInfo app = {VK_STRUCTURE_TYPE_APPLICATION_INFO,
                                 NULL,
                                 "illum vulkan host",
                                 1,
                                 NULL,
                                 0,
                                 VK_API_VERSION_1_1};
  const VkInstanceCreateInfo instanceInfo = {
      VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO, NULL, 0, &app, 0, NULL, 0, NULL};
  VkInstance instance;
  CHECK(vkCreateInstance(&instanceInfo, NULL, &instance));
  uint32_t count = 1;
  VkPhysicalDevice physical;
  const VkResult found = vkEnumeratePhysicalDevices(instance, &count, &physical);
  if ((found != VK_SUCCESS && found != VK_INCOMPLETE) || count == 0) {
    fprintf(stderr, "vulkan_host: no Vulkan device (install mesa-vulkan-drivers for lavapipe)\n");
    return 1;
  }
  VkPhysicalDeviceProperties properties;
  vkGetPhysicalDeviceProperties(physical, &properties);
  fprintf(stderr, "vulkan_host: %s\n", properties.deviceName);
  vkGetPhysicalDeviceMemoryProperties(physical, &memoryTypes);
  VkQueueFamilyProperties families[16];
  uint32_t familyCount = 16, family = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &familyCount, families);
  while (family < familyCount && !(families[family].queueFlags & VK_QUEUE_GRAPHICS_BIT)) ++family;
  const float priority = 1.0f;
  const VkDeviceQueueCreateInfo queueInfo = {
      VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO, NULL, 0, family, 1, &priority};
  const VkDeviceCreateInfo deviceInfo = {
      VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, NULL, 0, 1, &queueInfo, 0, NULL, 0, NULL, NULL};
  CHECK(vkCreateDevice(physical, &deviceInfo, NULL, &device));
  VkQueue queue;
  vkGetDeviceQueue(device, family, 0, &queue);

  // The images drawn into, and a buffer to read the colour back through.
  const VkFormat colorFormat = VK_FORMAT_R8G8B8A8_UNORM;  // linear values stored as they are
  const VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;
  VkDeviceMemory colorMemory, depthMemory, readbackMemory;
  VkImage color =
      makeImage(colorFormat, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                &colorMemory);
  VkImage depth = makeImage(depthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, &depthMemory);
  VkImageView colorView = makeView(color, colorFormat, VK_IMAGE_ASPECT_COLOR_BIT);
  VkImageView depthView = makeView(depth, depthFormat, VK_IMAGE_ASPECT_DEPTH_BIT);
  const VkDeviceSize frameBytes = 4 * SCENE_WIDTH * SCENE_HEIGHT;
  VkBuffer readback =
      makeBuffer(VK_BUFFER_USAGE_TRANSFER_DST_BIT, frameBytes, NULL, &readbackMemory);

  const VkAttachmentDescription attachments[2] = {
      {0, colorFormat, VK_SAMPLE_COUNT_1_BIT, VK_ATTACHMENT_LOAD_OP_CLEAR,
       VK_ATTACHMENT_STORE_OP_STORE, VK_ATTACHMENT_LOAD_OP_DONT_CARE,
       VK_ATTACHMENT_STORE_OP_DONT_CARE, VK_IMAGE_LAYOUT_UNDEFINED,
       VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL},
      {0, depthFormat, VK_SAMPLE_COUNT_1_BIT, VK_ATTACHMENT_LOAD_OP_CLEAR,
       VK_ATTACHMENT_STORE_OP_DONT_CARE, VK_ATTACHMENT_LOAD_OP_DONT_CARE,
       VK_ATTACHMENT_STORE_OP_DONT_CARE, VK_IMAGE_LAYOUT_UNDEFINED,
       VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL}};
  const VkAttachmentReference colorRef = {0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  const VkAttachmentReference depthRef = {1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
  const VkSubpassDescription subpass = {
      0, VK_PIPELINE_BIND_POINT_GRAPHICS, 0, NULL, 1, &colorRef, NULL, &depthRef, 0, NULL};
  // The copy after the pass waits for the colour writes.
  const VkSubpassDependency after = {0,
                                     VK_SUBPASS_EXTERNAL,
                                     VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                                     VK_PIPELINE_STAGE_TRANSFER_BIT,
                                     VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
                                     VK_ACCESS_TRANSFER_READ_BIT,
                                     0};
  const VkRenderPassCreateInfo passInfo = {
      VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO, NULL, 0, 2, attachments, 1, &subpass, 1, &after};
  VkRenderPass pass;
  CHECK(vkCreateRenderPass(device, &passInfo, NULL, &pass));
  const VkImageView views[2] = {colorView, depthView};
  const VkFramebufferCreateInfo framebufferInfo = {VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO,
                                                   NULL,
                                                   0,
                                                   pass,
                                                   2,
                                                   views,
                                                   SCENE_WIDTH,
                                                   SCENE_HEIGHT,
                                                   1};
  VkFramebuffer framebuffer;
  CHECK(vkCreateFramebuffer(device, &framebufferInfo, NULL, &framebuffer));

  // The mesh: illumPosition at location 0 (binding 0), illumNormal at location 1 (binding 1).
  SphereMesh mesh = sceneSphere();
  const VkDeviceSize vec3Bytes = sizeof(float) * 3 * (VkDeviceSize)mesh.vertexCount;
  VkDeviceMemory positionMemory, normalMemory, indexMemory, uniformMemory;
  VkBuffer positions =
      makeBuffer(VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vec3Bytes, mesh.positions, &positionMemory);
  VkBuffer normals =
      makeBuffer(VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vec3Bytes, mesh.normals, &normalMemory);
  VkBuffer indices =
      makeBuffer(VK_BUFFER_USAGE_INDEX_BUFFER_BIT, sizeof(uint16_t) * (VkDeviceSize)mesh.indexCount,
                 mesh.indices, &indexMemory);

  // The uniforms: the matrices (Vulkan's clip depth 0..1), the material, lights in view space.
  IllumUniforms uniforms;
  memset(&uniforms, 0, sizeof uniforms);
  float model[16], view[16], projection[16], normalView[9];
  sceneModel(model);
  sceneView(view);
  sceneProjection(projection, (float)SCENE_WIDTH / SCENE_HEIGHT, 1);
  multiply(view, model, uniforms.viewFromLocal);
  multiply(projection, uniforms.viewFromLocal, uniforms.clipFromLocal);
  normalMatrix(uniforms.viewFromLocal, normalView);
  for (int column = 0; column < 3; ++column)
    memcpy(&uniforms.normalViewFromLocal[4 * column], &normalView[3 * column], 3 * sizeof(float));
  memcpy(uniforms.ambientIntensity, kAmbientIntensity, sizeof kAmbientIntensity);
  memcpy(uniforms.material.baseColor, kBaseColor, sizeof kBaseColor);
  uniforms.material.kAmbient = kAmbient, uniforms.material.kDiffuse = kDiffuse;
  uniforms.material.kSpecular = kSpecular;
  uniforms.material.shininess = kShininess, uniforms.material.normalized = 1;
  for (int j = 0; j < lights; ++j) {
    toView(view, kLightPosition[j], uniforms.lights[j].position);
    memcpy(uniforms.lights[j].intensity, kLightIntensity[j], sizeof kLightIntensity[j]);
  }
  VkBuffer uniformBuffer =
      makeBuffer(VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, sizeof uniforms, &uniforms, &uniformMemory);

  // One descriptor: the uniform buffer at set 0, binding 0, for both stages.
  const VkDescriptorSetLayoutBinding binding = {
      0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1,
      VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, NULL};
  const VkDescriptorSetLayoutCreateInfo setLayoutInfo = {
      VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO, NULL, 0, 1, &binding};
  VkDescriptorSetLayout setLayout;
  CHECK(vkCreateDescriptorSetLayout(device, &setLayoutInfo, NULL, &setLayout));
  const VkDescriptorPoolSize poolSize = {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1};
  const VkDescriptorPoolCreateInfo poolInfo = {
      VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO, NULL, 0, 1, 1, &poolSize};
  VkDescriptorPool descriptorPool;
  CHECK(vkCreateDescriptorPool(device, &poolInfo, NULL, &descriptorPool));
  const VkDescriptorSetAllocateInfo setInfo = {VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO, NULL,
                                               descriptorPool, 1, &setLayout};
  VkDescriptorSet set;
  CHECK(vkAllocateDescriptorSets(device, &setInfo, &set));
  const VkDescriptorBufferInfo bufferInfo = {uniformBuffer, 0, sizeof uniforms};
  const VkWriteDescriptorSet write = {
      VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, NULL, set,         0,   0, 1,
      VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,      NULL, &bufferInfo, NULL};
  vkUpdateDescriptorSets(device, 1, &write, 0, NULL);

  // The pipeline: the exported SPIR-V as it is.
  const VkPipelineLayoutCreateInfo layoutInfo = {
      VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO, NULL, 0, 1, &setLayout, 0, NULL};
  VkPipelineLayout layout;
  CHECK(vkCreatePipelineLayout(device, &layoutInfo, NULL, &layout));
  VkShaderModule vertex = loadSpirv(argv[1], argv[2], "vert");
  VkShaderModule fragment = loadSpirv(argv[1], argv[2], "frag");
  const VkPipelineShaderStageCreateInfo stages[2] = {
      {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, NULL, 0, VK_SHADER_STAGE_VERTEX_BIT,
       vertex, "main", NULL},
      {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, NULL, 0, VK_SHADER_STAGE_FRAGMENT_BIT,
       fragment, "main", NULL}};
  const VkVertexInputBindingDescription bindings[2] = {
      {0, 3 * sizeof(float), VK_VERTEX_INPUT_RATE_VERTEX},
      {1, 3 * sizeof(float), VK_VERTEX_INPUT_RATE_VERTEX}};
  const VkVertexInputAttributeDescription inputs[2] = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0},
                                                       {1, 1, VK_FORMAT_R32G32B32_SFLOAT, 0}};
  const VkPipelineVertexInputStateCreateInfo vertexInput = {
      VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO, NULL, 0, 2, bindings, 2, inputs};
  const VkPipelineInputAssemblyStateCreateInfo assembly = {
      VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO, NULL, 0,
      VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST, VK_FALSE};
  // A negative height (Vulkan 1.1) makes clip +Y point up, as in OpenGL, so the same matrices
  // and the same counter-clockwise front faces work.
  const VkViewport viewport = {
      0.0f, (float)SCENE_HEIGHT, (float)SCENE_WIDTH, -(float)SCENE_HEIGHT, 0.0f, 1.0f};
  const VkRect2D scissor = {{0, 0}, {SCENE_WIDTH, SCENE_HEIGHT}};
  const VkPipelineViewportStateCreateInfo viewportState = {
      VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO, NULL, 0, 1, &viewport, 1, &scissor};
  const VkPipelineRasterizationStateCreateInfo raster = {
      VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO,
      NULL,
      0,
      VK_FALSE,
      VK_FALSE,
      VK_POLYGON_MODE_FILL,
      VK_CULL_MODE_BACK_BIT,
      VK_FRONT_FACE_COUNTER_CLOCKWISE,
      VK_FALSE,
      0.0f,
      0.0f,
      0.0f,
      1.0f};
  const VkPipelineMultisampleStateCreateInfo multisample = {
      VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO,
      NULL,
      0,
      VK_SAMPLE_COUNT_1_BIT,
      VK_FALSE,
      0.0f,
      NULL,
      VK_FALSE,
      VK_FALSE};
  const VkPipelineDepthStencilStateCreateInfo depthState = {
      VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO,
      NULL,
      0,
      VK_TRUE,
      VK_TRUE,
      VK_COMPARE_OP_LESS,
      VK_FALSE,
      VK_FALSE,
      {0},
      {0},
      0.0f,
      1.0f};
  const VkPipelineColorBlendAttachmentState blendAttachment = {
      VK_FALSE,
      0,
      0,
      0,
      0,
      0,
      0,
      VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT |
          VK_COLOR_COMPONENT_A_BIT};
  const VkPipelineColorBlendStateCreateInfo blend = {
      VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO,
      NULL,
      0,
      VK_FALSE,
      VK_LOGIC_OP_COPY,
      1,
      &blendAttachment,
      {0, 0, 0, 0}};
  const VkGraphicsPipelineCreateInfo pipelineInfo = {
      VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO,
      NULL,
      0,
      2,
      stages,
      &vertexInput,
      &assembly,
      NULL,
      &viewportState,
      &raster,
      &multisample,
      &depthState,
      &blend,
      NULL,
      layout,
      pass,
      0,
      VK_NULL_HANDLE,
      -1};
  VkPipeline pipeline;
  CHECK(vkCreateGraphicsPipelines(device, VK_NULL_HANDLE, 1, &pipelineInfo, NULL, &pipeline));

  // --- frame: one command buffer draws the sphere and copies the image to the readback buffer.
  const VkCommandPoolCreateInfo commandPoolInfo = {VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO, NULL,
                                                   0, family};
  VkCommandPool commandPool;
  CHECK(vkCreateCommandPool(device, &commandPoolInfo, NULL, &commandPool));
  const VkCommandBufferAllocateInfo commandInfo = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                                   NULL, commandPool,
                                                   VK_COMMAND_BUFFER_LEVEL_PRIMARY, 1};
  VkCommandBuffer commands;
  CHECK(vkAllocateCommandBuffers(device, &commandInfo, &commands));
  const VkCommandBufferBeginInfo begin = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO, NULL,
                                          VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT, NULL};
  CHECK(vkBeginCommandBuffer(commands, &begin));
  VkClearValue clears[2];
  memset(clears, 0, sizeof clears);
  memcpy(clears[0].color.float32, kBackground, sizeof kBackground);
  clears[0].color.float32[3] = 1.0f;
  clears[1].depthStencil.depth = 1.0f;
  const VkRenderPassBeginInfo passBegin = {
      VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO, NULL, pass, framebuffer, scissor, 2, clears};
  vkCmdBeginRenderPass(commands, &passBegin, VK_SUBPASS_CONTENTS_INLINE);
  vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
  vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &set, 0, NULL);
  const VkBuffer vertexBuffers[2] = {positions, normals};
  const VkDeviceSize offsets[2] = {0, 0};
  vkCmdBindVertexBuffers(commands, 0, 2, vertexBuffers, offsets);
  vkCmdBindIndexBuffer(commands, indices, 0, VK_INDEX_TYPE_UINT16);
  vkCmdDrawIndexed(commands, (uint32_t)mesh.indexCount, 1, 0, 0, 0);
  vkCmdEndRenderPass(commands);
  const VkBufferImageCopy region = {
      0, 0, 0, {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1}, {0, 0, 0}, {SCENE_WIDTH, SCENE_HEIGHT, 1}};
  vkCmdCopyImageToBuffer(commands, color, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback, 1,
                         &region);
  // The host reads the buffer after the copy.
  const VkBufferMemoryBarrier toHost = {VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER,
                                        NULL,
                                        VK_ACCESS_TRANSFER_WRITE_BIT,
                                        VK_ACCESS_HOST_READ_BIT,
                                        VK_QUEUE_FAMILY_IGNORED,
                                        VK_QUEUE_FAMILY_IGNORED,
                                        readback,
                                        0,
                                        VK_WHOLE_SIZE};
  vkCmdPipelineBarrier(commands, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 0,
                       NULL, 1, &toHost, 0, NULL);
  CHECK(vkEndCommandBuffer(commands));
  const VkSubmitInfo submit = {
      VK_STRUCTURE_TYPE_SUBMIT_INFO, NULL, 0, NULL, NULL, 1, &commands, 0, NULL};
  CHECK(vkQueueSubmit(queue, 1, &submit, VK_NULL_HANDLE));
  CHECK(vkQueueWaitIdle(queue));

  // Vulkan's row 0 is the top of the image, as a PNG's is.
  void* pixels;
  CHECK(vkMapMemory(device, readbackMemory, 0, frameBytes, 0, &pixels));
  const int written =
      stbi_write_png(argv[4], SCENE_WIDTH, SCENE_HEIGHT, 4, pixels, 4 * SCENE_WIDTH);
  vkUnmapMemory(device, readbackMemory);

  // --- cleanup, in reverse order of creation.
  vkDestroyCommandPool(device, commandPool, NULL);
  vkDestroyPipeline(device, pipeline, NULL);
  vkDestroyShaderModule(device, vertex, NULL);
  vkDestroyShaderModule(device, fragment, NULL);
  vkDestroyPipelineLayout(device, layout, NULL);
  vkDestroyDescriptorPool(device, descriptorPool, NULL);
  vkDestroyDescriptorSetLayout(device, setLayout, NULL);
  const VkBuffer buffers[5] = {uniformBuffer, indices, normals, positions, readback};
  const VkDeviceMemory memories[5] = {uniformMemory, indexMemory, normalMemory, positionMemory,
                                      readbackMemory};
  for (int i = 0; i < 5; ++i) {
    vkDestroyBuffer(device, buffers[i], NULL);
    vkFreeMemory(device, memories[i], NULL);
  }
  freeSphere(&mesh);
  vkDestroyFramebuffer(device, framebuffer, NULL);
  vkDestroyRenderPass(device, pass, NULL);
  vkDestroyImageView(device, depthView, NULL);
  vkDestroyImageView(device, colorView, NULL);
  vkDestroyImage(device, depth, NULL);
  vkDestroyImage(device, color, NULL);
  vkFreeMemory(device, depthMemory, NULL);
  vkFreeMemory(device, colorMemory, NULL);
  vkDestroyDevice(device, NULL);
  vkDestroyInstance(instance, NULL);
  if (!written) fprintf(stderr, "vulkan_host: cannot write %s\n", argv[4]);
  return written ? 0 : 1;
}
