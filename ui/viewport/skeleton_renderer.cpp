#include "skeleton_renderer.h"

#include "orbit_camera.h"
#include "skeleton_scene.h"

#include <QFile>
#include <QtMath>

#include <cmath>
#include <cstring>
#include <vector>

namespace kg::ui {
namespace {

constexpr int kInstanceCapacity = 1024;   // >= all of SkeletonScene's lists together
constexpr int kUniformSize = 96;          // mat4 + vec4 eye + vec4 light

struct MeshData {
    std::vector<float> vertices;          // position xyz, normal xyz
    std::vector<quint16> indices;
};

// Unit cylinder: radius 1 around +y, y from 0 to 1, with caps; outward faces CCW.
MeshData cylinderMesh(int sides)
{
    MeshData m;
    auto vertex = [&](float x, float y, float z, float nx, float ny, float nz) {
        m.vertices.insert(m.vertices.end(), {x, y, z, nx, ny, nz});
        return quint16(m.vertices.size() / 6 - 1);
    };
    for (int i = 0; i <= sides; ++i) {
        const float a = 2.0f * float(M_PI) * float(i) / float(sides);
        const float c = std::cos(a), s = std::sin(a);
        vertex(c, 0, s, c, 0, s);
        vertex(c, 1, s, c, 0, s);
    }
    for (int i = 0; i < sides; ++i) {
        const quint16 b0 = quint16(2 * i), t0 = quint16(2 * i + 1), b1 = quint16(2 * i + 2), t1 = quint16(2 * i + 3);
        m.indices.insert(m.indices.end(), {b0, t0, b1, b1, t0, t1});
    }
    for (int cap = 0; cap < 2; ++cap) {
        const float y = float(cap), ny = cap ? 1.0f : -1.0f;
        const quint16 centre = vertex(0, y, 0, 0, ny, 0);
        const quint16 first = quint16(centre + 1);
        for (int i = 0; i <= sides; ++i) {
            const float a = 2.0f * float(M_PI) * float(i) / float(sides);
            vertex(std::cos(a), y, std::sin(a), 0, ny, 0);
        }
        for (int i = 0; i < sides; ++i) {
            const quint16 a = quint16(first + i), b = quint16(first + i + 1);
            if (cap)
                m.indices.insert(m.indices.end(), {centre, b, a});
            else
                m.indices.insert(m.indices.end(), {centre, a, b});
        }
    }
    return m;
}

// Unit UV sphere; outward faces CCW.
MeshData sphereMesh(int rings, int segments)
{
    MeshData m;
    for (int r = 0; r <= rings; ++r) {
        const float v = float(M_PI) * float(r) / float(rings);
        for (int s = 0; s <= segments; ++s) {
            const float u = 2.0f * float(M_PI) * float(s) / float(segments);
            const float x = std::sin(v) * std::cos(u), y = std::cos(v), z = std::sin(v) * std::sin(u);
            m.vertices.insert(m.vertices.end(), {x, y, z, x, y, z});
        }
    }
    const int row = segments + 1;
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const quint16 a = quint16(r * row + s), b = quint16(a + row), c = quint16(a + 1), d = quint16(b + 1);
            m.indices.insert(m.indices.end(), {a, c, b, c, d, b});
        }
    return m;
}

// Floor grid at y = 0: 10 m square, a line every 0.5 m, brighter every metre, the
// world x axis red and z axis blue.
std::vector<float> gridLines()
{
    std::vector<float> v;
    auto line = [&](float x0, float z0, float x1, float z1, float r, float g, float b, float a) {
        v.insert(v.end(), {x0, 0, z0, r, g, b, a, x1, 0, z1, r, g, b, a});
    };
    const float extent = 5.0f;
    for (int i = -10; i <= 10; ++i) {
        const float p = 0.5f * float(i);
        const bool major = i % 2 == 0;
        const float grey = major ? 0.55f : 0.42f, alpha = major ? 0.55f : 0.35f;
        if (i == 0) {
            line(-extent, 0, extent, 0, 0.85f, 0.3f, 0.3f, 0.8f);   // x axis
            line(0, -extent, 0, extent, 0.3f, 0.45f, 0.9f, 0.8f);   // z axis
            continue;
        }
        line(-extent, p, extent, p, grey, grey, grey, alpha);
        line(p, -extent, p, extent, grey, grey, grey, alpha);
    }
    return v;
}

QShader loadShader(const QString& name, QString* error)
{
    QFile f(QStringLiteral(":/viewport/shaders/%1.qsb").arg(name));
    if (!f.open(QIODevice::ReadOnly)) {
        *error = QStringLiteral("viewport shader %1 is missing from the resources").arg(name);
        return {};
    }
    QShader s = QShader::fromSerialized(f.readAll());
    if (!s.isValid())
        *error = QStringLiteral("viewport shader %1 does not load").arg(name);
    return s;
}

} // namespace

struct SkeletonRenderer::Resources {
    std::unique_ptr<QRhiBuffer> meshVertices[SkeletonScene::kMeshCount];
    std::unique_ptr<QRhiBuffer> meshIndices[SkeletonScene::kMeshCount];
    quint32 indexCount[SkeletonScene::kMeshCount] = {};
    std::unique_ptr<QRhiBuffer> instances;
    std::unique_ptr<QRhiBuffer> grid;
    quint32 gridVertices = 0;
    std::unique_ptr<QRhiBuffer> uniforms;
    // One set of bindings per pipeline, all on the same uniform buffer. Qt 6.4's
    // OpenGL backend sets a program's uniforms only when the bindings set on the
    // command buffer change (or are new to that pipeline): with one shared set the
    // second and third programs kept the first frame's camera while the grid moved.
    std::unique_ptr<QRhiShaderResourceBindings> solidBindings, ghostBindings, lineBindings;
    std::unique_ptr<QRhiGraphicsPipeline> solid, ghost, lines;
    // HUD
    std::unique_ptr<QRhiBuffer> hudQuad, hudUniforms;
    std::unique_ptr<QRhiSampler> hudSampler;
    std::unique_ptr<QRhiTexture> hudTexture;
    std::unique_ptr<QRhiShaderResourceBindings> hudBindings;
    std::unique_ptr<QRhiGraphicsPipeline> hud;
    QRhiRenderPassDescriptor* pass = nullptr;
    int sampleCount = 1;
    qint64 hudKey = -1;
    bool staticUploaded = false;
    MeshData meshes[SkeletonScene::kMeshCount];
    std::vector<float> gridData;
};

SkeletonRenderer::SkeletonRenderer() = default;
SkeletonRenderer::~SkeletonRenderer() = default;

void SkeletonRenderer::release()
{
    r_.reset();
    rhi_ = nullptr;
}

namespace {

using Resources = SkeletonRenderer::Resources;

QRhiGraphicsPipeline::TargetBlend premultipliedBlend()
{
    QRhiGraphicsPipeline::TargetBlend premultiplied;
    premultiplied.enable = true;
    premultiplied.srcColor = QRhiGraphicsPipeline::One;
    premultiplied.dstColor = QRhiGraphicsPipeline::OneMinusSrcAlpha;
    premultiplied.srcAlpha = QRhiGraphicsPipeline::One;
    premultiplied.dstAlpha = QRhiGraphicsPipeline::OneMinusSrcAlpha;
    return premultiplied;
}

// The meshes', instances', grid's and uniforms' buffers and the three pipelines'
// bindings; nullptr, or what could not be created.
const char* createBuffers(Resources& r, QRhi* rhi)
{
    for (int mesh = 0; mesh < SkeletonScene::kMeshCount; ++mesh) {
        const MeshData& d = r.meshes[mesh];
        r.meshVertices[mesh].reset(rhi->newBuffer(QRhiBuffer::Immutable, QRhiBuffer::VertexBuffer, quint32(d.vertices.size() * sizeof(float))));
        r.meshIndices[mesh].reset(rhi->newBuffer(QRhiBuffer::Immutable, QRhiBuffer::IndexBuffer, quint32(d.indices.size() * sizeof(quint16))));
        r.indexCount[mesh] = quint32(d.indices.size());
        if (!r.meshVertices[mesh]->create() || !r.meshIndices[mesh]->create())
            return "mesh buffers";
    }
    r.instances.reset(rhi->newBuffer(QRhiBuffer::Dynamic, QRhiBuffer::VertexBuffer, kInstanceCapacity * sizeof(MeshInstance)));
    r.grid.reset(rhi->newBuffer(QRhiBuffer::Immutable, QRhiBuffer::VertexBuffer, quint32(r.gridData.size() * sizeof(float))));
    r.gridVertices = quint32(r.gridData.size() / 7);
    r.uniforms.reset(rhi->newBuffer(QRhiBuffer::Dynamic, QRhiBuffer::UniformBuffer, kUniformSize));
    if (!r.instances->create() || !r.grid->create() || !r.uniforms->create())
        return "buffers";
    for (auto* bindings : {&r.solidBindings, &r.ghostBindings, &r.lineBindings}) {
        bindings->reset(rhi->newShaderResourceBindings());
        (*bindings)->setBindings({QRhiShaderResourceBinding::uniformBuffer(
            0, QRhiShaderResourceBinding::VertexStage | QRhiShaderResourceBinding::FragmentStage, r.uniforms.get())});
        if (!(*bindings)->create())
            return "shader bindings";
    }
    return nullptr;
}

// The solid, ghost (translucent) and line pipelines; nullptr, or what failed.
const char* createScenePipelines(Resources& r, QRhi* rhi, const QShader& skelVert, const QShader& skelFrag,
                                 const QShader& lineVert, const QShader& lineFrag)
{
    QRhiVertexInputLayout solidLayout;
    solidLayout.setBindings({{6 * sizeof(float)}, {sizeof(MeshInstance), QRhiVertexInputBinding::PerInstance}});
    solidLayout.setAttributes({{0, 0, QRhiVertexInputAttribute::Float3, 0},
                               {0, 1, QRhiVertexInputAttribute::Float3, 3 * sizeof(float)},
                               {1, 2, QRhiVertexInputAttribute::Float4, 0},
                               {1, 3, QRhiVertexInputAttribute::Float4, 16},
                               {1, 4, QRhiVertexInputAttribute::Float4, 32},
                               {1, 5, QRhiVertexInputAttribute::Float4, 48},
                               {1, 6, QRhiVertexInputAttribute::Float4, 64}});
    auto solidPipeline = [&](bool translucent) {
        QRhiGraphicsPipeline* p = rhi->newGraphicsPipeline();
        p->setShaderStages({{QRhiShaderStage::Vertex, skelVert}, {QRhiShaderStage::Fragment, skelFrag}});
        p->setVertexInputLayout(solidLayout);
        p->setShaderResourceBindings(translucent ? r.ghostBindings.get() : r.solidBindings.get());
        p->setRenderPassDescriptor(r.pass);
        p->setSampleCount(r.sampleCount);
        p->setDepthTest(true);
        p->setDepthWrite(!translucent);
        p->setCullMode(QRhiGraphicsPipeline::Back);
        if (translucent)
            p->setTargetBlends({premultipliedBlend()});
        return p;
    };
    r.solid.reset(solidPipeline(false));
    r.ghost.reset(solidPipeline(true));

    r.lines.reset(rhi->newGraphicsPipeline());
    QRhiVertexInputLayout lineLayout;
    lineLayout.setBindings({{7 * sizeof(float)}});
    lineLayout.setAttributes({{0, 0, QRhiVertexInputAttribute::Float3, 0}, {0, 1, QRhiVertexInputAttribute::Float4, 3 * sizeof(float)}});
    r.lines->setShaderStages({{QRhiShaderStage::Vertex, lineVert}, {QRhiShaderStage::Fragment, lineFrag}});
    r.lines->setVertexInputLayout(lineLayout);
    r.lines->setShaderResourceBindings(r.lineBindings.get());
    r.lines->setRenderPassDescriptor(r.pass);
    r.lines->setSampleCount(r.sampleCount);
    r.lines->setTopology(QRhiGraphicsPipeline::Lines);
    r.lines->setDepthTest(true);
    r.lines->setDepthWrite(false);
    r.lines->setTargetBlends({premultipliedBlend()});
    if (!r.solid->create() || !r.ghost->create() || !r.lines->create())
        return "pipelines";
    return nullptr;
}

// The HUD's quad, texture (a 1x1 placeholder until the first image arrives),
// bindings and pipeline; nullptr, or what failed.
const char* createHud(Resources& r, QRhi* rhi, const QShader& hudVert, const QShader& hudFrag)
{
    r.hudQuad.reset(rhi->newBuffer(QRhiBuffer::Dynamic, QRhiBuffer::VertexBuffer, 6 * 4 * sizeof(float)));
    r.hudUniforms.reset(rhi->newBuffer(QRhiBuffer::Dynamic, QRhiBuffer::UniformBuffer, 64));
    r.hudSampler.reset(rhi->newSampler(QRhiSampler::Nearest, QRhiSampler::Nearest, QRhiSampler::None,
                                       QRhiSampler::ClampToEdge, QRhiSampler::ClampToEdge));
    r.hudTexture.reset(rhi->newTexture(QRhiTexture::RGBA8, QSize(1, 1)));
    if (!r.hudQuad->create() || !r.hudUniforms->create() || !r.hudSampler->create() || !r.hudTexture->create())
        return "HUD resources";
    r.hudBindings.reset(rhi->newShaderResourceBindings());
    r.hudBindings->setBindings(
        {QRhiShaderResourceBinding::uniformBuffer(0, QRhiShaderResourceBinding::VertexStage, r.hudUniforms.get()),
         QRhiShaderResourceBinding::sampledTexture(1, QRhiShaderResourceBinding::FragmentStage, r.hudTexture.get(),
                                                   r.hudSampler.get())});
    if (!r.hudBindings->create())
        return "HUD bindings";
    r.hud.reset(rhi->newGraphicsPipeline());
    QRhiVertexInputLayout hudLayout;
    hudLayout.setBindings({{4 * sizeof(float)}});
    hudLayout.setAttributes({{0, 0, QRhiVertexInputAttribute::Float4, 0}});
    r.hud->setShaderStages({{QRhiShaderStage::Vertex, hudVert}, {QRhiShaderStage::Fragment, hudFrag}});
    r.hud->setVertexInputLayout(hudLayout);
    r.hud->setShaderResourceBindings(r.hudBindings.get());
    r.hud->setRenderPassDescriptor(r.pass);
    r.hud->setSampleCount(r.sampleCount);
    r.hud->setTargetBlends({premultipliedBlend()});
    if (!r.hud->create())
        return "HUD pipeline";
    return nullptr;
}

} // namespace

bool SkeletonRenderer::initialize(QRhi* rhi, QRhiRenderPassDescriptor* pass, int sampleCount, QString* error)
{
    release();
    auto r = std::make_unique<Resources>();
    r->pass = pass;
    r->sampleCount = sampleCount;
    r->meshes[SkeletonScene::Cylinder] = cylinderMesh(16);
    r->meshes[SkeletonScene::Sphere] = sphereMesh(10, 16);
    r->gridData = gridLines();

    QString e;
    const QShader skelVert = loadShader(QStringLiteral("skeleton.vert"), &e);
    const QShader skelFrag = loadShader(QStringLiteral("skeleton.frag"), &e);
    const QShader lineVert = loadShader(QStringLiteral("lines.vert"), &e);
    const QShader lineFrag = loadShader(QStringLiteral("lines.frag"), &e);
    const QShader hudVert = loadShader(QStringLiteral("hud.vert"), &e);
    const QShader hudFrag = loadShader(QStringLiteral("hud.frag"), &e);
    if (!e.isEmpty()) {
        *error = e;
        return false;
    }
    const char* failed = createBuffers(*r, rhi);
    if (!failed)
        failed = createScenePipelines(*r, rhi, skelVert, skelFrag, lineVert, lineFrag);
    if (!failed)
        failed = createHud(*r, rhi, hudVert, hudFrag);
    if (failed) {
        *error = QStringLiteral("viewport: could not create the %1").arg(QLatin1String(failed));
        return false;
    }
    r_ = std::move(r);
    rhi_ = rhi;
    return true;
}

void SkeletonRenderer::render(QRhiCommandBuffer* cb, QRhiRenderTarget* target, const SkeletonScene& scene,
                              const OrbitCamera& camera, const QImage* hud, QRhiResourceUpdateBatch* afterPass)
{
    Resources& r = *r_;
    const QSize size = target->pixelSize();
    QRhiResourceUpdateBatch* u = rhi_->nextResourceUpdateBatch();
    if (!r.staticUploaded) {
        for (int mesh = 0; mesh < SkeletonScene::kMeshCount; ++mesh) {
            u->uploadStaticBuffer(r.meshVertices[mesh].get(), r.meshes[mesh].vertices.data());
            u->uploadStaticBuffer(r.meshIndices[mesh].get(), r.meshes[mesh].indices.data());
        }
        u->uploadStaticBuffer(r.grid.get(), r.gridData.data());
        r.staticUploaded = true;
    }

    const QMatrix4x4 viewProjection = rhi_->clipSpaceCorrMatrix() * camera.projection(size) * camera.view();
    const QVector3D eye = camera.eye();
    const QVector3D light = (camera.target() - eye).normalized() + QVector3D(0.35f, -0.8f, -0.2f);
    float uniforms[24];
    std::memcpy(uniforms, viewProjection.constData(), 16 * sizeof(float));
    const float tail[8] = {eye.x(), eye.y(), eye.z(), 1.0f, light.x(), light.y(), light.z(), 0.0f};
    std::memcpy(uniforms + 16, tail, sizeof(tail));
    u->updateDynamicBuffer(r.uniforms.get(), 0, kUniformSize, uniforms);

    // Instances: the four lists back to back (opaque cylinders, opaque spheres,
    // ghost cylinders, ghost spheres); each draw starts at its list's offset.
    quint32 offsets[SkeletonScene::kLayerCount][SkeletonScene::kMeshCount] = {};
    quint32 counts[SkeletonScene::kLayerCount][SkeletonScene::kMeshCount] = {};
    quint32 used = 0;
    for (int layer = 0; layer < SkeletonScene::kLayerCount; ++layer)
        for (int mesh = 0; mesh < SkeletonScene::kMeshCount; ++mesh) {
            const auto& list = scene.instances(SkeletonScene::Layer(layer), SkeletonScene::Mesh(mesh));
            const quint32 n = std::min<quint32>(quint32(list.size()), kInstanceCapacity - used);
            offsets[layer][mesh] = used;
            counts[layer][mesh] = n;
            if (n > 0)
                u->updateDynamicBuffer(r.instances.get(), used * sizeof(MeshInstance), n * sizeof(MeshInstance), list.data());
            used += n;
        }

    const bool drawHud = hud && !hud->isNull();
    if (drawHud) {
        if (hud->cacheKey() != r.hudKey) {
            if (r.hudTexture->pixelSize() != hud->size()) {
                r.hudTexture->setPixelSize(hud->size());
                r.hudTexture->create();          // the bindings keep pointing at the same object
                r.hudBindings->create();
            }
            u->uploadTexture(r.hudTexture.get(), *hud);
            r.hudKey = hud->cacheKey();
        }
        const float w = float(hud->width()), h = float(hud->height()), x = 8.0f, y = 8.0f;
        const float quad[24] = {x, y, 0, 0, x, y + h, 0, 1, x + w, y, 1, 0, x + w, y, 1, 0, x, y + h, 0, 1, x + w, y + h, 1, 1};
        u->updateDynamicBuffer(r.hudQuad.get(), 0, sizeof(quad), quad);
        QMatrix4x4 ortho;
        ortho.ortho(0, float(size.width()), float(size.height()), 0, -1, 1);
        const QMatrix4x4 pixelToClip = rhi_->clipSpaceCorrMatrix() * ortho;
        u->updateDynamicBuffer(r.hudUniforms.get(), 0, 64, pixelToClip.constData());
    }

    const QColor bg = background();
    cb->beginPass(target, bg, {1.0f, 0}, u);
    const QRhiViewport viewport(0, 0, float(size.width()), float(size.height()));

    cb->setGraphicsPipeline(r.lines.get());
    cb->setViewport(viewport);
    cb->setShaderResources();
    const QRhiCommandBuffer::VertexInput gridInput(r.grid.get(), 0);
    cb->setVertexInput(0, 1, &gridInput);
    cb->draw(r.gridVertices);

    for (int layer = 0; layer < SkeletonScene::kLayerCount; ++layer) {
        cb->setGraphicsPipeline(layer == SkeletonScene::Opaque ? r.solid.get() : r.ghost.get());
        cb->setViewport(viewport);
        cb->setShaderResources();
        for (int mesh = 0; mesh < SkeletonScene::kMeshCount; ++mesh) {
            if (counts[layer][mesh] == 0)
                continue;
            const QRhiCommandBuffer::VertexInput inputs[2] = {
                {r.meshVertices[mesh].get(), 0}, {r.instances.get(), offsets[layer][mesh] * quint32(sizeof(MeshInstance))}};
            cb->setVertexInput(0, 2, inputs, r.meshIndices[mesh].get(), 0, QRhiCommandBuffer::IndexUInt16);
            cb->drawIndexed(r.indexCount[mesh], counts[layer][mesh]);
        }
    }

    if (drawHud) {
        cb->setGraphicsPipeline(r.hud.get());
        cb->setViewport(viewport);
        cb->setShaderResources();
        const QRhiCommandBuffer::VertexInput hudInput(r.hudQuad.get(), 0);
        cb->setVertexInput(0, 1, &hudInput);
        cb->draw(6);
    }
    cb->endPass(afterPass);
}

} // namespace kg::ui
