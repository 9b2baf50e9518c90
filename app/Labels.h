#pragma once
// Readable, translated names for values that files keep in their internal spelling (fidelity
// presets, radar modes, SAR layers), and numbers in the user's locale. The values written to
// requests and sessions never change; only what the operator reads does.
#include "sar/SnapshotParams.h"

#include <QCoreApplication>
#include <QString>

#include <string>

namespace sarsnap::app {

/// The layers of a snapshot the SAR display can show.
enum class SarLayer { Final, Reflectivity, Elevation, ShadowMask, Incidence };
inline constexpr SarLayer kSarLayers[] = {SarLayer::Final, SarLayer::Reflectivity, SarLayer::Elevation, SarLayer::ShadowMask,
                                          SarLayer::Incidence};

struct Labels {
    Q_DECLARE_TR_FUNCTIONS(Labels)
public:
    static QString fidelity(core::Fidelity f);
    static QString fidelityTip(core::Fidelity f);
    /// "Ground map" for "map"; an unknown mode (a user's table) keeps its own name.
    static QString mode(const std::string& name);
    static QString layer(SarLayer l);
    /// A number in the default locale with `decimals` decimals ("15,00" in German).
    static QString num(double v, int decimals);
    /// "1.3 nmi", "0.65 nmi" (decimals as needed, up to 2).
    static QString nmi(double v);
    static QString feet(double v);
    static QString degrees(double v, int decimals = 1);
};

} // namespace sarsnap::app
