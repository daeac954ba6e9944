#include "document/mesh_codec.h"

#include "document/json_reader.h"
#include "geometry/error.h"
#include "geometry/mesh_cleanup.h"

#include <QByteArray>
#include <QCryptographicHash>
#include <QtEndian>
#include <bit>
#include <cmath>
#include <cstring>

namespace geocover::document {
namespace {

constexpr auto kEncoding = "f64le-i32le-zlib-base64";
// Far beyond any panel, but small enough that a hand-edited count cannot make us allocate
// gigabytes before the data is checked.
constexpr int kMaxVertices = 50'000'000;
constexpr int kMaxTriangles = 100'000'000;

QByteArray positionBytes(const geometry::TriangleMesh& mesh) {
    QByteArray bytes(static_cast<qsizetype>(mesh.positions.size() * 3 * sizeof(double)),
                     Qt::Uninitialized);
    char* out = bytes.data();
    for (const geometry::Vec3& p : mesh.positions)
        for (int k = 0; k < 3; ++k) {
            const quint64 bits = qToLittleEndian(std::bit_cast<quint64>(p[k]));
            std::memcpy(out, &bits, sizeof bits);
            out += sizeof bits;
        }
    return bytes;
}

QByteArray indexBytes(const geometry::TriangleMesh& mesh) {
    QByteArray bytes(static_cast<qsizetype>(mesh.triangles.size() * 3 * sizeof(std::int32_t)),
                     Qt::Uninitialized);
    char* out = bytes.data();
    for (const geometry::Triangle& t : mesh.triangles)
        for (std::int32_t index : t) {
            const qint32 le = qToLittleEndian(static_cast<qint32>(index));
            std::memcpy(out, &le, sizeof le);
            out += sizeof le;
        }
    return bytes;
}

// base64 → zlib → raw bytes of exactly `expected` length, or a message naming the field.
QByteArray unpack(const JsonField& field, qsizetype expected) {
    const QByteArray text = field.string().toLatin1();
    auto decoded = QByteArray::fromBase64Encoding(text, QByteArray::AbortOnBase64DecodingErrors);
    if (decoded.decodingStatus != QByteArray::Base64DecodingStatus::Ok)
        field.fail(QStringLiteral("not valid base64"));
    const QByteArray& packed = decoded.decoded;
    if (packed.size() < 4)
        field.fail(QStringLiteral("compressed data is truncated"));
    // qCompress puts the uncompressed size first (big-endian): check it before inflating, so a
    // damaged header cannot make us allocate a huge buffer.
    const quint32 claimed = qFromBigEndian<quint32>(packed.constData());
    if (static_cast<qsizetype>(claimed) != expected)
        field.fail(QString("holds %1 bytes, the counts need %2").arg(claimed).arg(expected));
    if (expected == 0)
        return {};
    // zlib cannot expand data more than about 1032:1; anything claiming more is damaged.
    if (expected / 1100 > packed.size())
        field.fail(QStringLiteral("compressed data is truncated"));
    const QByteArray raw = qUncompress(packed);
    if (raw.size() != expected)
        field.fail(QStringLiteral("compressed data is damaged"));
    return raw;
}

} // namespace

QJsonObject encodeMesh(const geometry::TriangleMesh& mesh) {
    return QJsonObject{
        {"encoding", kEncoding},
        {"vertices", static_cast<qint64>(mesh.positions.size())},
        {"triangles", static_cast<qint64>(mesh.triangles.size())},
        {"positions", QString::fromLatin1(qCompress(positionBytes(mesh)).toBase64())},
        {"indices", QString::fromLatin1(qCompress(indexBytes(mesh)).toBase64())},
    };
}

geometry::TriangleMesh decodeMesh(const JsonField& field) {
    if (field["encoding"].string() != QLatin1String(kEncoding))
        field["encoding"].fail(QString("unknown mesh encoding (expected %1)").arg(kEncoding));
    const int vertices = field["vertices"].integer(3, kMaxVertices);
    const int triangles = field["triangles"].integer(1, kMaxTriangles);
    const QByteArray positions =
        unpack(field["positions"], qsizetype(vertices) * 3 * qsizetype(sizeof(double)));
    const QByteArray indices =
        unpack(field["indices"], qsizetype(triangles) * 3 * qsizetype(sizeof(qint32)));

    geometry::TriangleMesh mesh;
    mesh.positions.resize(static_cast<std::size_t>(vertices));
    const char* in = positions.constData();
    for (int v = 0; v < vertices; ++v)
        for (int k = 0; k < 3; ++k) {
            const double x = std::bit_cast<double>(qFromLittleEndian<quint64>(in));
            in += sizeof(quint64);
            if (!std::isfinite(x))
                field["positions"].fail(
                    QString("vertex %1 has a coordinate that is not finite").arg(v));
            mesh.positions[static_cast<std::size_t>(v)][k] = x;
        }
    mesh.triangles.resize(static_cast<std::size_t>(triangles));
    in = indices.constData();
    for (int t = 0; t < triangles; ++t) {
        geometry::Triangle& tri = mesh.triangles[static_cast<std::size_t>(t)];
        for (int k = 0; k < 3; ++k) {
            tri[static_cast<std::size_t>(k)] = qFromLittleEndian<qint32>(in);
            in += sizeof(qint32);
            if (tri[static_cast<std::size_t>(k)] < 0 ||
                tri[static_cast<std::size_t>(k)] >= vertices)
                field["indices"].fail(QString("triangle %1 uses vertex %2, out of range [0, %3)")
                                          .arg(t)
                                          .arg(tri[static_cast<std::size_t>(k)])
                                          .arg(vertices));
        }
        if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2])
            field["indices"].fail(QString("triangle %1 repeats a vertex").arg(t));
    }
    try {
        geometry::validateMesh(mesh); // the same limits as every imported mesh (coordinate range)
    } catch (const InputError& e) {
        field["positions"].fail(QString::fromStdString(e.what()));
    }
    return mesh;
}

QString meshDigest(const geometry::TriangleMesh& mesh) {
    QCryptographicHash hash(QCryptographicHash::Sha256);
    hash.addData(positionBytes(mesh));
    hash.addData(indexBytes(mesh));
    return QString::fromLatin1(hash.result().toHex());
}

} // namespace geocover::document
