<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>KernelPresets</name>
    <message>
        <location filename="../app/panels/workbench/KernelPresets.cpp" line="31"/>
        <source>report 1 × 4 (squint 15..60°)</source>
        <translation>Bericht 1 × 4 (Schielwinkel 15..60°)</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/KernelPresets.cpp" line="32"/>
        <source>report 4 × 8 (squint below 15°)</source>
        <translation>Bericht 4 × 8 (Schielwinkel unter 15°)</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/KernelPresets.cpp" line="33"/>
        <source>Gaussian 5 × 9 (σ 1 × 2 px)</source>
        <translation>Gauß 5 × 9 (σ 1 × 2 px)</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/KernelPresets.cpp" line="34"/>
        <source>Gaussian azimuth 1 × 7 (σ 1.5 px)</source>
        <translation>Gauß in Azimut 1 × 7 (σ 1,5 px)</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/KernelPresets.cpp" line="35"/>
        <source>sinc-like azimuth 1 × 9 (Hann-windowed, main lobe 4 px)</source>
        <translation>sinc-artig in Azimut 1 × 9 (Hann-Fenster, Hauptkeule 4 px)</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/KernelPresets.cpp" line="52"/>
        <source>none (1 × 1)</source>
        <translation>keiner (1 × 1)</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/KernelPresets.cpp" line="60"/>
        <source>report 3 × 3 box</source>
        <translation>Bericht 3 × 3 Mittelwert</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/KernelPresets.cpp" line="61"/>
        <source>Gaussian 5 × 5 (σ 1 px)</source>
        <translation>Gauß 5 × 5 (σ 1 px)</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/KernelPresets.cpp" line="62"/>
        <source>none (1 × 1: hard shadow edges)</source>
        <translation>keiner (1 × 1: harte Schattenkanten)</translation>
    </message>
</context>
<context>
    <name>Labels</name>
    <message>
        <location filename="../app/Labels.cpp" line="12"/>
        <source>1989 report</source>
        <translation>Bericht 1989</translation>
    </message>
    <message>
        <location filename="../app/Labels.cpp" line="13"/>
        <source>Fast</source>
        <translation>Schnell</translation>
    </message>
    <message>
        <location filename="../app/Labels.cpp" line="14"/>
        <source>Default</source>
        <translation>Standard</translation>
    </message>
    <message>
        <location filename="../app/Labels.cpp" line="15"/>
        <source>Reference (slow)</source>
        <translation>Referenz (langsam)</translation>
    </message>
    <message>
        <location filename="../app/Labels.cpp" line="23"/>
        <source>The 1989 report&apos;s approximations: flat earth, parallel rays</source>
        <translation>Die Näherungen des Berichts von 1989: flache Erde, parallele Strahlen</translation>
    </message>
    <message>
        <location filename="../app/Labels.cpp" line="24"/>
        <source>Coarser shadows, quickest on this workstation</source>
        <translation>Gröbere Schatten, am schnellsten auf diesem Arbeitsplatz</translation>
    </message>
    <message>
        <location filename="../app/Labels.cpp" line="25"/>
        <source>Radial sweeps, curved earth: near the reference at a fraction of its cost</source>
        <translation>Radiale Abtastung, gekrümmte Erde: nahe an der Referenz bei einem Bruchteil ihres Aufwands</translation>
    </message>
    <message>
        <location filename="../app/Labels.cpp" line="26"/>
        <source>The reference path: every ray, supersampled (about 7 times slower at 4096)</source>
        <translation>Das Referenzverfahren: jeder Strahl, überabgetastet (bei 4096 etwa 7-mal langsamer)</translation>
    </message>
    <message>
        <location filename="../app/Labels.cpp" line="33"/>
        <source>Ground map</source>
        <translation>Bodenkarte</translation>
    </message>
    <message>
        <location filename="../app/Labels.cpp" line="34"/>
        <source>Search</source>
        <translation>Suche</translation>
    </message>
    <message>
        <location filename="../app/Labels.cpp" line="35"/>
        <source>Spotlight</source>
        <translation>Spotlight-Modus</translation>
    </message>
    <message>
        <location filename="../app/Labels.cpp" line="36"/>
        <source>Noiseless (analysis)</source>
        <translation>Rauschfrei (Analyse)</translation>
    </message>
    <message>
        <location filename="../app/Labels.cpp" line="43"/>
        <source>Final image</source>
        <translation>Endbild</translation>
    </message>
    <message>
        <location filename="../app/Labels.cpp" line="44"/>
        <source>Reflectivity</source>
        <translation>Reflektivität</translation>
    </message>
    <message>
        <location filename="../app/Labels.cpp" line="45"/>
        <source>Elevation</source>
        <translation>Geländehöhe</translation>
    </message>
    <message>
        <location filename="../app/Labels.cpp" line="46"/>
        <source>Shadow mask</source>
        <translation>Schattenmaske</translation>
    </message>
    <message>
        <location filename="../app/Labels.cpp" line="47"/>
        <source>Incidence (I.N)</source>
        <translation>Einfall (I·N)</translation>
    </message>
    <message>
        <location filename="../app/Labels.cpp" line="57"/>
        <source>%1 nmi</source>
        <translation>%1 NM</translation>
    </message>
    <message>
        <location filename="../app/Labels.cpp" line="60"/>
        <source>%1 ft</source>
        <translation>%1 ft</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <location filename="../app/SessionAutosave.cpp" line="168"/>
        <source>The autosaved session %1 could not be read (%2); it was moved to %1.corrupt</source>
        <translation>Die automatisch gespeicherte Sitzung %1 konnte nicht gelesen werden (%2); sie wurde nach %1.corrupt verschoben</translation>
    </message>
    <message>
        <location filename="../app/SessionAutosave.cpp" line="174"/>
        <source>not a sarsnap autosave</source>
        <translation>keine automatische Sicherung von sarsnap</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <location filename="../app/main.cpp" line="37"/>
        <source>SAR snapshot simulation workstation</source>
        <translation>Arbeitsplatz zur Simulation von SAR-Aufnahmen</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="40"/>
        <source>User interface language (de, en).</source>
        <translation>Sprache der Bedienoberfläche (de, en).</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="41"/>
        <source>Open the embedded default scene, not the last session.</source>
        <translation>Die eingebaute Standardszene öffnen, nicht die letzte Sitzung.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="44"/>
        <source>Scene manifest to open</source>
        <translation>Zu öffnendes Szenenmanifest</translation>
    </message>
</context>
<context>
    <name>sarsnap::app::ABComparePanel</name>
    <message>
        <location filename="../app/panels/ABComparePanel.cpp" line="58"/>
        <source>A ← current request</source>
        <translation>A ← aktuelle Anforderung</translation>
    </message>
    <message>
        <location filename="../app/panels/ABComparePanel.cpp" line="59"/>
        <source>B ← current request</source>
        <translation>B ← aktuelle Anforderung</translation>
    </message>
    <message>
        <location filename="../app/panels/ABComparePanel.cpp" line="64"/>
        <source>&lt;b&gt;A&lt;/b&gt;</source>
        <translation>&lt;b&gt;A&lt;/b&gt;</translation>
    </message>
    <message>
        <location filename="../app/panels/ABComparePanel.cpp" line="68"/>
        <source>&lt;b&gt;B&lt;/b&gt;</source>
        <translation>&lt;b&gt;B&lt;/b&gt;</translation>
    </message>
    <message>
        <location filename="../app/panels/ABComparePanel.cpp" line="73"/>
        <source>Compare</source>
        <translation>Vergleichen</translation>
    </message>
    <message>
        <location filename="../app/panels/ABComparePanel.cpp" line="75"/>
        <source>Run A and B on the current patch, mode and seed</source>
        <translation>A und B auf dem aktuellen Ausschnitt, Modus und Startwert rechnen</translation>
    </message>
    <message>
        <location filename="../app/panels/ABComparePanel.cpp" line="78"/>
        <source>side by side</source>
        <translation>nebeneinander</translation>
    </message>
    <message>
        <location filename="../app/panels/ABComparePanel.cpp" line="78"/>
        <source>flip (F)</source>
        <translation>umschalten (F)</translation>
    </message>
    <message>
        <location filename="../app/panels/ABComparePanel.cpp" line="78"/>
        <source>difference B − A</source>
        <translation>Differenz B − A</translation>
    </message>
    <message>
        <location filename="../app/panels/ABComparePanel.cpp" line="83"/>
        <source>Choose A and B, then Compare.</source>
        <translation>A und B wählen, dann Vergleichen.</translation>
    </message>
    <message>
        <location filename="../app/panels/ABComparePanel.cpp" line="95"/>
        <source>changed parameter</source>
        <translation>geänderter Parameter</translation>
    </message>
    <message>
        <location filename="../app/panels/ABComparePanel.cpp" line="95"/>
        <location filename="../app/panels/ABComparePanel.cpp" line="102"/>
        <source>A</source>
        <translation>A</translation>
    </message>
    <message>
        <location filename="../app/panels/ABComparePanel.cpp" line="95"/>
        <location filename="../app/panels/ABComparePanel.cpp" line="102"/>
        <source>B</source>
        <translation>B</translation>
    </message>
    <message>
        <location filename="../app/panels/ABComparePanel.cpp" line="103"/>
        <source>mean</source>
        <translation>Mittelwert</translation>
    </message>
    <message>
        <location filename="../app/panels/ABComparePanel.cpp" line="103"/>
        <source>std</source>
        <translation>Std.-Abw.</translation>
    </message>
    <message>
        <location filename="../app/panels/ABComparePanel.cpp" line="103"/>
        <source>in shadow</source>
        <translation>im Schatten</translation>
    </message>
    <message>
        <location filename="../app/panels/ABComparePanel.cpp" line="103"/>
        <source>saturated</source>
        <translation>gesättigt</translation>
    </message>
    <message>
        <location filename="../app/panels/ABComparePanel.cpp" line="103"/>
        <source>RMSE B − A</source>
        <translation>RMSE B − A</translation>
    </message>
    <message>
        <location filename="../app/panels/ABComparePanel.cpp" line="103"/>
        <source>max |B − A|</source>
        <translation>max |B − A|</translation>
    </message>
    <message>
        <location filename="../app/panels/ABComparePanel.cpp" line="104"/>
        <source>pixels changed</source>
        <translation>Pixel geändert</translation>
    </message>
    <message>
        <location filename="../app/panels/ABComparePanel.cpp" line="111"/>
        <source>Histogram of A (grey levels 0..255)</source>
        <translation>Histogramm von A (Graustufen 0..255)</translation>
    </message>
    <message>
        <location filename="../app/panels/ABComparePanel.cpp" line="112"/>
        <source>Histogram of B (grey levels 0..255)</source>
        <translation>Histogramm von B (Graustufen 0..255)</translation>
    </message>
    <message>
        <location filename="../app/panels/ABComparePanel.cpp" line="113"/>
        <source>Histogram A</source>
        <translation>Histogramm A</translation>
    </message>
    <message>
        <location filename="../app/panels/ABComparePanel.cpp" line="115"/>
        <source>Histogram B</source>
        <translation>Histogramm B</translation>
    </message>
    <message>
        <location filename="../app/panels/ABComparePanel.cpp" line="136"/>
        <source>preset…</source>
        <translation>Voreinstellung…</translation>
    </message>
    <message>
        <location filename="../app/panels/ABComparePanel.cpp" line="158"/>
        <location filename="../app/panels/ABComparePanel.cpp" line="164"/>
        <source>current request</source>
        <translation>aktuelle Anforderung</translation>
    </message>
    <message>
        <location filename="../app/panels/ABComparePanel.cpp" line="176"/>
        <source>Running A and B…</source>
        <translation>A und B werden gerechnet…</translation>
    </message>
    <message>
        <location filename="../app/panels/ABComparePanel.cpp" line="197"/>
        <source>Not compared: %1</source>
        <translation>Nicht verglichen: %1</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/panels/ABComparePanel.cpp" line="235"/>
        <source>A: %1 · params %2    B: %3 · params %4    %n parameter(s) differ; RMSE %5 grey levels</source>
        <translation>
            <numerusform>A: %1 · Parameter %2    B: %3 · Parameter %4    %n Parameter unterscheidet sich; RMSE %5 Graustufen</numerusform>
            <numerusform>A: %1 · Parameter %2    B: %3 · Parameter %4    %n Parameter unterscheiden sich; RMSE %5 Graustufen</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/panels/ABComparePanel.cpp" line="248"/>
        <source>A: %1</source>
        <translation>A: %1</translation>
    </message>
    <message>
        <location filename="../app/panels/ABComparePanel.cpp" line="248"/>
        <source>B: %1</source>
        <translation>B: %1</translation>
    </message>
    <message>
        <location filename="../app/panels/ABComparePanel.cpp" line="249"/>
        <source>B − A (red brighter, blue darker; ±%1)</source>
        <translation>B − A (rot heller, blau dunkler; ±%1)</translation>
    </message>
</context>
<context>
    <name>sarsnap::app::BlurPage</name>
    <message>
        <location filename="../app/panels/workbench/BlurPage.cpp" line="26"/>
        <source>Large kernel below squint</source>
        <translation>Großer Kern unter Schielwinkel</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/BlurPage.cpp" line="27"/>
        <source>No blur above squint</source>
        <translation>Keine Unschärfe über Schielwinkel</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/BlurPage.cpp" line="40"/>
        <source>&lt;b&gt;Large kernel&lt;/b&gt; (squint below the first threshold; report 4 × 8)</source>
        <translation>&lt;b&gt;Großer Kern&lt;/b&gt; (Schielwinkel unter der ersten Schwelle; Bericht 4 × 8)</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/BlurPage.cpp" line="47"/>
        <source>&lt;b&gt;Small kernel&lt;/b&gt; (squint between the thresholds; report 1 × 4)</source>
        <translation>&lt;b&gt;Kleiner Kern&lt;/b&gt; (Schielwinkel zwischen den Schwellen; Bericht 1 × 4)</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/BlurPage.cpp" line="83"/>
        <location filename="../app/panels/workbench/BlurPage.cpp" line="91"/>
        <source>large</source>
        <translation>groß</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/BlurPage.cpp" line="84"/>
        <location filename="../app/panels/workbench/BlurPage.cpp" line="91"/>
        <source>small</source>
        <translation>klein</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/BlurPage.cpp" line="88"/>
        <source>At the current geometry (squint %1°) no blur applies.</source>
        <translation>Bei der aktuellen Geometrie (Schielwinkel %1°) wirkt keine Unschärfe.</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/BlurPage.cpp" line="89"/>
        <source>At the current geometry (squint %1°) the %2 kernel applies.</source>
        <translation>Bei der aktuellen Geometrie (Schielwinkel %1°) wirkt der Kern „%2“.</translation>
    </message>
</context>
<context>
    <name>sarsnap::app::BrighteningPage</name>
    <message>
        <location filename="../app/panels/workbench/BrighteningPage.cpp" line="20"/>
        <source>Brighten beyond the leading edges of features</source>
        <translation>Hinter den Vorderkanten von Objekten aufhellen</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/BrighteningPage.cpp" line="21"/>
        <source>Height step</source>
        <translation>Höhenstufe</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/BrighteningPage.cpp" line="22"/>
        <source>Pixels</source>
        <translation>Pixel</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/BrighteningPage.cpp" line="26"/>
        <source>2^</source>
        <translation>2^</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/BrighteningPage.cpp" line="29"/>
        <source>Factor</source>
        <translation>Faktor</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/BrighteningPage.cpp" line="30"/>
        <source>Mark the pixels it touched (magenta)</source>
        <translation>Betroffene Pixel markieren (magenta)</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/BrighteningPage.cpp" line="35"/>
        <source>A rise of the feature height of at least the step, seen from the radar, is a leading edge (a wall facing the radar); the pixels beyond it are multiplied by the factor and limited to 255.</source>
        <translation>Ein Anstieg der Objekthöhe um mindestens die Stufe, vom Radar aus gesehen, ist eine Vorderkante (eine dem Radar zugewandte Wand); die Pixel dahinter werden mit dem Faktor multipliziert und auf 255 begrenzt.</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/BrighteningPage.cpp" line="42"/>
        <source>= × %1</source>
        <translation>= × %1</translation>
    </message>
</context>
<context>
    <name>sarsnap::app::CorrelationPanel</name>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="46"/>
        <location filename="../app/panels/CorrelationPanel.cpp" line="233"/>
        <source>SAR</source>
        <translation>SAR</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="46"/>
        <location filename="../app/panels/CorrelationPanel.cpp" line="233"/>
        <source>Visual</source>
        <translation>Sicht</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="46"/>
        <location filename="../app/panels/CorrelationPanel.cpp" line="233"/>
        <source>IR</source>
        <translation>IR</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="52"/>
        <source>Local mean solar time of the patch; visual and IR follow, the radar does not change</source>
        <translation>Mittlere Ortszeit des Patches; Sicht und IR folgen ihr, das Radar bleibt unverändert</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="57"/>
        <source>LWIR 8-12 um</source>
        <translation>LWIR 8-12 um</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="58"/>
        <source>MWIR 3-5 um</source>
        <translation>MWIR 3-5 um</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="61"/>
        <source>White hot</source>
        <translation>Weiß heiß</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="62"/>
        <source>Black hot</source>
        <translation>Schwarz heiß</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="68"/>
        <source>Band radiance shown mid-grey, W/(m2 sr)</source>
        <translation>Strahldichte im Band, die als Mittelgrau erscheint, W/(m2 sr)</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="73"/>
        <source>Grey levels per W/(m2 sr)</source>
        <translation>Graustufen je W/(m2 sr)</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="74"/>
        <source>Auto gain</source>
        <translation>Auto-Verstärkung</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="157"/>
        <source>Side by side</source>
        <translation>Nebeneinander</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="158"/>
        <source>Single: SAR</source>
        <translation>Einzeln: SAR</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="159"/>
        <source>Single: visual</source>
        <translation>Einzeln: Sicht</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="160"/>
        <source>Single: IR</source>
        <translation>Einzeln: IR</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="161"/>
        <source>Swipe visual | IR</source>
        <translation>Wischen Sicht | IR</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="162"/>
        <source>Swipe SAR | visual</source>
        <translation>Wischen SAR | Sicht</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="163"/>
        <source>Swipe SAR | IR</source>
        <translation>Wischen SAR | IR</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="164"/>
        <source>Blend visual over IR</source>
        <translation>Sicht über IR blenden</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="165"/>
        <source>Blend SAR over visual</source>
        <translation>SAR über Sicht blenden</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="83"/>
        <source>Swipe position or blend weight</source>
        <translation>Wischposition oder Überblendanteil</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="94"/>
        <source>Time of day</source>
        <translation>Tageszeit</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="101"/>
        <source>View</source>
        <translation>Ansicht</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="95"/>
        <source>Band</source>
        <translation>Band</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="110"/>
        <source>Level</source>
        <translation>Pegel</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="112"/>
        <source>Gain</source>
        <translation>Verstärkung</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="127"/>
        <location filename="../app/panels/CorrelationPanel.cpp" line="130"/>
        <source>%1 local</source>
        <translation>%1 Ortszeit</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="256"/>
        <source>Visual and IR unavailable: %1</source>
        <translation>Sicht und IR nicht verfügbar: %1</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="264"/>
        <source>Computing visual and IR for %1 ...</source>
        <translation>Berechne Sicht und IR für %1 ...</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="283"/>
        <source>Visual and IR failed: %1</source>
        <translation>Sicht und IR fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="294"/>
        <source>Sun azimuth %1, elevation %2 deg; visual + IR in %3 ms%4</source>
        <translation>Sonnenazimut %1, Sonnenhöhe %2 Grad; Sicht + IR in %3 ms%4</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="297"/>
        <source> (thermal tables built in %1 ms)</source>
        <translation> (Wärmetabellen in %1 ms erstellt)</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="297"/>
        <source> (thermal tables reused)</source>
        <translation> (Wärmetabellen wiederverwendet)</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="324"/>
        <source>row %1 col %2  lat %3 lon %4  elevation %5 m  height %6 m  material %7  SAR %8</source>
        <translation>Zeile %1 Spalte %2  Breite %3 Länge %4  Gelände %5 m  Objekthöhe %6 m  Material %7  SAR %8</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="334"/>
        <source>
visual RGB %1,%2,%3  %4  IR %5 K (%6 C)  radiance %7 W/(m2 sr)</source>
        <translation>
Sicht RGB %1,%2,%3  %4  IR %5 K (%6 C)  Strahldichte %7 W/(m2 sr)</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="338"/>
        <source>sunlit</source>
        <translation>sonnenbeschienen</translation>
    </message>
    <message>
        <location filename="../app/panels/CorrelationPanel.cpp" line="338"/>
        <source>sun shadow</source>
        <translation>Sonnenschatten</translation>
    </message>
</context>
<context>
    <name>sarsnap::app::CoverageController</name>
    <message>
        <location filename="../app/CoverageController.cpp" line="73"/>
        <source>Coverage</source>
        <translation>Abdeckung</translation>
    </message>
    <message>
        <location filename="../app/CoverageController.cpp" line="75"/>
        <source>Shade the ground the radar cannot see from the ownship at its altitude (out to the range limit)</source>
        <translation>Gelände schattieren, das das Radar vom eigenen Flugzeug in dessen Flughöhe nicht sieht (bis zur Entfernungsgrenze)</translation>
    </message>
    <message>
        <location filename="../app/CoverageController.cpp" line="78"/>
        <source>Predicted before the snapshot, by the snapshot&apos;s own shadow stage on a 128 x 128 grid</source>
        <translation>Vor der Aufnahme vorhergesagt, mit der Schattenstufe der Aufnahme selbst auf einem 128 × 128-Raster</translation>
    </message>
    <message>
        <location filename="../app/CoverageController.cpp" line="142"/>
        <source>Predicting...</source>
        <translation>Vorhersage läuft...</translation>
    </message>
    <message>
        <location filename="../app/CoverageController.cpp" line="184"/>
        <source>No prediction: %1</source>
        <translation>Keine Vorhersage: %1</translation>
    </message>
    <message>
        <location filename="../app/CoverageController.cpp" line="187"/>
        <source>Predicted shadow %1 % of the patch; depression %2 / %3 / %4 deg (near / centre / far)</source>
        <translation>Vorhergesagter Schatten %1 % des Patches; Depressionswinkel %2 / %3 / %4 Grad (nah / Mitte / fern)</translation>
    </message>
</context>
<context>
    <name>sarsnap::app::ExerciseController</name>
    <message>
        <location filename="../app/ExerciseController.cpp" line="23"/>
        <source>New exercise</source>
        <translation>Neue Übung</translation>
    </message>
    <message>
        <location filename="../app/ExerciseController.cpp" line="30"/>
        <source>Trial %1 could not be rendered: %2</source>
        <translation>Durchgang %1 konnte nicht berechnet werden: %2</translation>
    </message>
    <message>
        <location filename="../app/ExerciseController.cpp" line="84"/>
        <source>Trial &apos;%1&apos; has no target yet: mark one on the map first.</source>
        <translation>Durchgang „%1“ hat noch kein Ziel: zuerst eines auf der Karte markieren.</translation>
    </message>
    <message>
        <location filename="../app/ExerciseController.cpp" line="85"/>
        <source>The exercise has no trial yet: record the current request first.</source>
        <translation>Die Übung hat noch keinen Durchgang: zuerst die aktuelle Anforderung aufzeichnen.</translation>
    </message>
    <message>
        <location filename="../app/ExerciseController.cpp" line="105"/>
        <source>trial %1</source>
        <translation>Durchgang %1</translation>
    </message>
    <message>
        <location filename="../app/ExerciseController.cpp" line="108"/>
        <source>A trial named &apos;%1&apos; exists already.</source>
        <translation>Ein Durchgang „%1“ existiert bereits.</translation>
    </message>
    <message>
        <location filename="../app/ExerciseController.cpp" line="112"/>
        <source>No scene is loaded.</source>
        <translation>Keine Szene geladen.</translation>
    </message>
    <message>
        <location filename="../app/ExerciseController.cpp" line="125"/>
        <source>Select a trial first.</source>
        <translation>Zuerst einen Durchgang auswählen.</translation>
    </message>
    <message>
        <location filename="../app/ExerciseController.cpp" line="128"/>
        <source>%1, %2 is outside the patch of trial &apos;%3&apos;.</source>
        <translation>%1, %2 liegt außerhalb des Patches von Durchgang „%3“.</translation>
    </message>
    <message>
        <location filename="../app/ExerciseController.cpp" line="129"/>
        <source>target %1</source>
        <translation>Ziel %1</translation>
    </message>
    <message>
        <location filename="../app/ExerciseController.cpp" line="181"/>
        <source>No trial is running.</source>
        <translation>Kein Durchgang läuft.</translation>
    </message>
</context>
<context>
    <name>sarsnap::app::ExercisePanel</name>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="102"/>
        <source>Exercise</source>
        <translation>Übung</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="105"/>
        <source>exercise name</source>
        <translation>Name der Übung</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="107"/>
        <source>New</source>
        <translation>Neu</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="108"/>
        <source>Open...</source>
        <translation>Öffnen...</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="109"/>
        <source>Save...</source>
        <translation>Speichern...</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="113"/>
        <location filename="../app/panels/ExercisePanel.cpp" line="247"/>
        <source>not saved</source>
        <translation>nicht gespeichert</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="120"/>
        <source>Trials and targets</source>
        <translation>Durchgänge und Ziele</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="126"/>
        <source>trial name</source>
        <translation>Name des Durchgangs</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="127"/>
        <source>Record current request</source>
        <translation>Aktuelle Anforderung aufzeichnen</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="128"/>
        <source>Add the request as it is now (scene, patch, ownship, mode, preset, seed) as a trial</source>
        <translation>Die Anforderung im jetzigen Stand (Szene, Patch, eigenes Flugzeug, Modus, Stufe, Startwert) als Durchgang hinzufügen</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="133"/>
        <source>target name (the trainee&apos;s prompt)</source>
        <translation>Zielname (die Aufgabe für den Schüler)</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="134"/>
        <source>Mark on map</source>
        <translation>Auf Karte markieren</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="135"/>
        <source>While ticked, a left click on the map adds a target there to the selected trial</source>
        <translation>Solange angehakt, fügt ein Linksklick auf die Karte dort ein Ziel zum gewählten Durchgang hinzu</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="136"/>
        <source>Snap to features</source>
        <translation>An Objekten einrasten</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="138"/>
        <source>A click within 10 pixels of a feature&apos;s vertex (a building corner, a road&apos;s junction or bend) takes that vertex</source>
        <translation>Ein Klick bis 10 Pixel neben einem Objektpunkt (Gebäudeecke, Straßenkreuzung oder -knick) übernimmt diesen Punkt</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="150"/>
        <source>Run and score</source>
        <translation>Durchführen und bewerten</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="154"/>
        <source>trainee id</source>
        <translation>Schüler-ID</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="155"/>
        <source>Start trial (trainee view)</source>
        <translation>Durchgang starten (Schüleransicht)</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="159"/>
        <source>trainee</source>
        <translation>Schüler</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="159"/>
        <source>trial</source>
        <translation>Durchgang</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="159"/>
        <source>target</source>
        <translation>Ziel</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="159"/>
        <source>error m</source>
        <translation>Fehler m</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="159"/>
        <source>error px</source>
        <translation>Fehler px</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="159"/>
        <source>time s</source>
        <translation>Zeit s</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="159"/>
        <source>zoom</source>
        <translation>Zoom</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="180"/>
        <source>No trial running.</source>
        <translation>Kein Durchgang läuft.</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="191"/>
        <source>Receiver gain (right = brighter)</source>
        <translation>Empfängerverstärkung (rechts = heller)</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="192"/>
        <source>Zoom -</source>
        <translation>Zoom -</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="193"/>
        <source>Zoom +</source>
        <translation>Zoom +</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="194"/>
        <source>Confirm answer</source>
        <translation>Antwort bestätigen</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="196"/>
        <source>Gain</source>
        <translation>Verstärkung</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="207"/>
        <source>New exercise</source>
        <translation>Neue Übung</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="210"/>
        <source>Open exercise</source>
        <translation>Übung öffnen</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="210"/>
        <location filename="../app/panels/ExercisePanel.cpp" line="214"/>
        <source>Exercise (*.json)</source>
        <translation>Übung (*.json)</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="214"/>
        <source>Save exercise</source>
        <translation>Übung speichern</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="236"/>
        <source>Select a trial first.</source>
        <translation>Zuerst einen Durchgang auswählen.</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="237"/>
        <source>The trial has no target yet.</source>
        <translation>Der Durchgang hat noch kein Ziel.</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="241"/>
        <source>Preparing the image...</source>
        <translation>Bild wird vorbereitet...</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="263"/>
        <source>Trial complete. Thank you: hand back to the instructor.</source>
        <translation>Durchgang beendet. Danke: bitte an den Ausbilder zurückgeben.</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="263"/>
        <source>Trial complete.</source>
        <translation>Durchgang beendet.</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="320"/>
        <source>Trial &apos;%1&apos;: truth (green) and answer (cyan); error %2 m, %3 px</source>
        <translation>Durchgang „%1“: Sollposition (grün) und Antwort (cyan); Fehler %2 m, %3 px</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="369"/>
        <source>%1 corner</source>
        <translation>Ecke (%1)</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="370"/>
        <source>%1 junction or bend</source>
        <translation>Kreuzung oder Knick (%1)</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="406"/>
        <source>trial: %1</source>
        <translation>Durchgang: %1</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="422"/>
        <source>Find %1 (target %2 of %3): click it, zoom or adjust the gain if needed, then Confirm.</source>
        <translation>%1 finden (Ziel %2 von %3): anklicken, bei Bedarf zoomen oder Verstärkung anpassen, dann „Antwort bestätigen“ drücken.</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="442"/>
        <source>%1: answers %2, error median %3 m, p90 %4 m; time median %5 s</source>
        <translation>%1: Antworten %2, Fehler Median %3 m, P90 %4 m; Zeit Median %5 s</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="446"/>
        <source>%1: answers %2, error median %3 m, p90 %4 m</source>
        <translation>%1: Antworten %2, Fehler Median %3 m, P90 %4 m</translation>
    </message>
    <message>
        <location filename="../app/panels/ExercisePanel.cpp" line="448"/>
        <source>results: %1</source>
        <translation>Ergebnisse: %1</translation>
    </message>
</context>
<context>
    <name>sarsnap::app::FarShorePage</name>
    <message>
        <location filename="../app/panels/workbench/FarShorePage.cpp" line="20"/>
        <source>Enhance land behind water-to-land transitions</source>
        <translation>Land hinter Wasser-Land-Übergängen verstärken</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/FarShorePage.cpp" line="24"/>
        <source>2^</source>
        <translation>2^</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/FarShorePage.cpp" line="27"/>
        <source>Factor</source>
        <translation>Faktor</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/FarShorePage.cpp" line="28"/>
        <source>Pixels behind the transition</source>
        <translation>Pixel hinter dem Übergang</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/FarShorePage.cpp" line="29"/>
        <source>water flag or reflectivity test</source>
        <translation>Wasser-Kennzeichen oder Reflektivitätstest</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/FarShorePage.cpp" line="29"/>
        <source>water flag only (features, sea rule)</source>
        <translation>nur Wasser-Kennzeichen (Objekte, Meeresregel)</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/FarShorePage.cpp" line="30"/>
        <source>pre-shadow reflectivity only (the report&apos;s test)</source>
        <translation>nur Reflektivität vor dem Schatten (Test des Berichts)</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/FarShorePage.cpp" line="31"/>
        <source>Water source</source>
        <translation>Wasserquelle</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/FarShorePage.cpp" line="32"/>
        <source>Water threshold (pre-shadow reflectivity)</source>
        <translation>Wasserschwelle (Reflektivität vor Schatten)</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/FarShorePage.cpp" line="33"/>
        <source>Mark the pixels it touched (cyan)</source>
        <translation>Betroffene Pixel markieren (cyan)</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/FarShorePage.cpp" line="38"/>
        <source>Water is, by the source chosen, where the plan view&apos;s water flag is set (water features, the sea rule) and/or where the pre-shadow reflectivity is at most the threshold (the report&apos;s 0..3: dark land such as asphalt counts too); the land pixels behind a transition, away from the radar, are multiplied by the factor and limited to 255.</source>
        <translation>Wasser ist, je nach gewählter Quelle, wo das Wasser-Kennzeichen der Draufsicht gesetzt ist (Wasserobjekte, Meeresregel) und/oder wo die Reflektivität vor dem Schatten höchstens die Schwelle erreicht (die 0..3 des Berichts: auch dunkles Land wie Asphalt zählt); die Landpixel hinter einem Übergang, vom Radar weg, werden mit dem Faktor multipliziert und auf 255 begrenzt.</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/FarShorePage.cpp" line="47"/>
        <source>= × %1</source>
        <translation>= × %1</translation>
    </message>
</context>
<context>
    <name>sarsnap::app::FileDialogs</name>
    <message>
        <location filename="../app/FileDialogs.cpp" line="70"/>
        <source>%1 does not exist.</source>
        <translation>%1 existiert nicht.</translation>
    </message>
    <message>
        <location filename="../app/FileDialogs.cpp" line="71"/>
        <source>%1 is not a file.</source>
        <translation>%1 ist keine Datei.</translation>
    </message>
    <message>
        <location filename="../app/FileDialogs.cpp" line="74"/>
        <source>%1 cannot be read: %2</source>
        <translation>%1 kann nicht gelesen werden: %2</translation>
    </message>
    <message>
        <location filename="../app/FileDialogs.cpp" line="88"/>
        <source>%1 is not a DEM: its contents are not %2 data.</source>
        <translation>%1 ist kein DGM: der Inhalt sind keine %2-Daten.</translation>
    </message>
</context>
<context>
    <name>sarsnap::app::HistoryModel</name>
    <message>
        <location filename="../app/panels/HistoryModel.cpp" line="184"/>
        <source>σ %1 (from mode)</source>
        <translation>σ %1 (vom Modus)</translation>
    </message>
    <message>
        <location filename="../app/panels/HistoryModel.cpp" line="185"/>
        <source>σ %1</source>
        <translation>σ %1</translation>
    </message>
    <message>
        <location filename="../app/panels/HistoryModel.cpp" line="186"/>
        <source>%1, %2, seed %3, %4</source>
        <translation>%1, %2, Startwert %3, %4</translation>
    </message>
    <message>
        <location filename="../app/panels/HistoryModel.cpp" line="191"/>
        <source>, preset %1</source>
        <translation>, Voreinstellung %1</translation>
    </message>
    <message>
        <location filename="../app/panels/HistoryModel.cpp" line="192"/>
        <source>, params %1</source>
        <translation>, Parameter %1</translation>
    </message>
    <message>
        <location filename="../app/panels/HistoryModel.cpp" line="205"/>
        <source>%1 · %2 · %3</source>
        <translation>%1 · %2 · %3</translation>
    </message>
    <message>
        <location filename="../app/panels/HistoryModel.cpp" line="206"/>
        <source>hdg %1</source>
        <translation>Kurs %1</translation>
    </message>
    <message>
        <location filename="../app/panels/HistoryModel.cpp" line="207"/>
        <source>%1 at %2</source>
        <translation>%1 in %2</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/panels/HistoryModel.cpp" line="208"/>
        <source> · %n variants</source>
        <translation>
            <numerusform> · %n Variante</numerusform>
            <numerusform> · %n Varianten</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/panels/HistoryModel.cpp" line="209"/>
        <source>#%1 %2</source>
        <translation>#%1 %2</translation>
    </message>
    <message>
        <location filename="../app/panels/HistoryModel.cpp" line="213"/>
        <source>Patch %1, %2; grid %3; %4 preset; %5 ms</source>
        <translation>Patch %1, %2; Raster %3; Stufe %4; %5 ms</translation>
    </message>
    <message>
        <location filename="../app/panels/HistoryModel.cpp" line="218"/>
        <source>Not held in memory: selecting it re-makes it (same image)</source>
        <translation>Nicht im Speicher: beim Auswählen wird sie neu erzeugt (dasselbe Bild)</translation>
    </message>
</context>
<context>
    <name>sarsnap::app::HistoryPanel</name>
    <message>
        <location filename="../app/panels/HistoryPanel.cpp" line="28"/>
        <source>This session&apos;s snapshots, one per geometry; select one to recall it and its settings</source>
        <translation>Die Aufnahmen dieser Sitzung, eine je Geometrie; eine auswählen ruft sie mit ihren Einstellungen auf</translation>
    </message>
    <message>
        <location filename="../app/panels/HistoryPanel.cpp" line="31"/>
        <source>Variants</source>
        <translation>Varianten</translation>
    </message>
    <message>
        <location filename="../app/panels/HistoryPanel.cpp" line="33"/>
        <source>Noise and mode variants of the selected geometry</source>
        <translation>Rausch- und Modusvarianten der gewählten Geometrie</translation>
    </message>
</context>
<context>
    <name>sarsnap::app::IncidencePage</name>
    <message>
        <location filename="../app/panels/workbench/IncidencePage.cpp" line="19"/>
        <source>k1 (ambient)</source>
        <translation>k1 (Umgebung)</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/IncidencePage.cpp" line="20"/>
        <source>k2 (multiplicative)</source>
        <translation>k2 (multiplikativ)</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/IncidencePage.cpp" line="21"/>
        <source>Collimated illumination (one direction for the patch, as gdaldem)</source>
        <translation>Parallele Beleuchtung (eine Richtung für den Ausschnitt, wie gdaldem)</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/IncidencePage.cpp" line="23"/>
        <source>Ro = Ri (k1 + TLU(k2 I.N)); I.N is the cosine of the angle between the surface normal and the direction to the antenna (on flat ground the sine of the grazing angle).</source>
        <translation>Ro = Ri (k1 + TLU(k2 I.N)); I.N ist der Kosinus des Winkels zwischen Flächennormale und Richtung zur Antenne (auf ebenem Grund der Sinus des Streifwinkels).</translation>
    </message>
</context>
<context>
    <name>sarsnap::app::MainWindow</name>
    <message>
        <location filename="../app/MainWindow.cpp" line="68"/>
        <source>sarsnap</source>
        <translation>sarsnap</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="137"/>
        <source>Snapshot cancelled; the previous one stays on screen</source>
        <translation>Aufnahme abgebrochen; die vorige bleibt angezeigt</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="141"/>
        <source>Snapshot refused</source>
        <translation>Aufnahme abgelehnt</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="77"/>
        <location filename="../app/MainWindow.cpp" line="235"/>
        <source>SAR</source>
        <translation>SAR</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="79"/>
        <source>Exercise</source>
        <translation>Übung</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="83"/>
        <source>SAR / visual / IR</source>
        <translation>SAR / Sicht / IR</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="85"/>
        <source>Out the window</source>
        <translation>Außensicht</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="87"/>
        <source>Workbench</source>
        <translation>Werkbank</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="90"/>
        <source>A/B</source>
        <translation>A/B</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="101"/>
        <source>History</source>
        <translation>Verlauf</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="190"/>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="191"/>
        <source>&amp;Open scene…</source>
        <translation>Szene ö&amp;ffnen…</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="193"/>
        <source>Open a scene manifest (JSON)</source>
        <translation>Ein Szenenmanifest (JSON) öffnen</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="194"/>
        <source>Open &amp;DEM…</source>
        <translation>&amp;DGM öffnen…</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="194"/>
        <source>Open a bare DEM, with optional feature files</source>
        <translation>Ein reines DGM öffnen, wahlweise mit Objektdateien</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="195"/>
        <source>Open &amp;default scene</source>
        <translation>&amp;Standardszene öffnen</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="196"/>
        <source>The embedded default scene generated by sarsnap</source>
        <translation>Die von sarsnap erzeugte eingebaute Standardszene</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="197"/>
        <source>&amp;Recent scenes</source>
        <translation>&amp;Zuletzt geöffnete Szenen</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="199"/>
        <source>&amp;Save session…</source>
        <translation>Sitzung &amp;speichern…</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="200"/>
        <source>Save session</source>
        <translation>Sitzung speichern</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="200"/>
        <location filename="../app/MainWindow.cpp" line="205"/>
        <source>Request JSON (*.json)</source>
        <translation>Anforderungs-JSON (*.json)</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="204"/>
        <source>&amp;Load session…</source>
        <translation>Sitzung &amp;laden…</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="205"/>
        <source>Load session</source>
        <translation>Sitzung laden</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="208"/>
        <source>&amp;Export snapshot…</source>
        <translation>Aufnahme &amp;exportieren…</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="209"/>
        <source>Export snapshot</source>
        <translation>Aufnahme exportieren</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="209"/>
        <source>PNG image (*.png);;GeoTIFF (*.tif)</source>
        <translation>PNG-Bild (*.png);;GeoTIFF (*.tif)</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="214"/>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="217"/>
        <source>&amp;Snapshot</source>
        <translation>&amp;Aufnahme</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="218"/>
        <source>&amp;Request snapshot</source>
        <translation>Aufnahme &amp;anfordern</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="220"/>
        <source>&amp;Cancel snapshot</source>
        <translation>Aufnahme a&amp;bbrechen</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="224"/>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="225"/>
        <source>&amp;Trainee view</source>
        <translation>&amp;Schüleransicht</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="228"/>
        <source>Full-screen display of the sensors the trainee may see (View &gt; Trainee sees) with only their display controls; leaving it asks for confirmation</source>
        <translation>Vollbildanzeige der Sensoren, die der Trainee sehen darf (Ansicht &gt; Trainee sieht), nur mit ihren Anzeigereglern; Verlassen fragt nach Bestätigung</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="234"/>
        <source>Trainee &amp;sees</source>
        <translation>Trainee &amp;sieht</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="235"/>
        <source>Visual</source>
        <translation>Sicht</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="235"/>
        <source>Infrared</source>
        <translation>Infrarot</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="251"/>
        <source>&amp;Fit snapshot</source>
        <translation>Aufnahme &amp;einpassen</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="276"/>
        <source>Loading %1…</source>
        <translation>Lade %1…</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="300"/>
        <source>%1 not opened; %2 stays loaded</source>
        <translation>%1 nicht geöffnet; %2 bleibt geladen</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="332"/>
        <source>Session restored after an unexpected exit: request a snapshot (F5) or pick one from the history</source>
        <translation>Sitzung nach unerwartetem Beenden wiederhergestellt: Aufnahme anfordern (F5) oder eine aus dem Verlauf wählen</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="379"/>
        <source>Restored the session autosaved at %1 (the workstation did not exit cleanly)</source>
        <translation>Automatisch gespeicherte Sitzung von %1 wiederhergestellt (der Arbeitsplatz wurde nicht ordnungsgemäß beendet)</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/MainWindow.cpp" line="384"/>
        <source>; exercise &apos;%1&apos; with %n trial(s)%2</source>
        <translation>
            <numerusform>; Übung &apos;%1&apos; mit %n Durchgang%2</numerusform>
            <numerusform>; Übung &apos;%1&apos; mit %n Durchgängen%2</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="386"/>
        <source>, not saved yet</source>
        <translation>, noch nicht gespeichert</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="421"/>
        <source>The same request as history entry #%1: shown again, not added</source>
        <translation>Dieselbe Anforderung wie Verlaufseintrag #%1: erneut gezeigt, nicht hinzugefügt</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="436"/>
        <source>Re-making history entry #%1…</source>
        <translation>Verlaufseintrag #%1 wird neu erzeugt…</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="468"/>
        <source>sarsnap — trainee display</source>
        <translation>sarsnap — Schüleranzeige</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="502"/>
        <source>Leave the trainee view?</source>
        <translation>Schüleransicht verlassen?</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="502"/>
        <source>Trainee view</source>
        <translation>Schüleransicht</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="503"/>
        <source>The instructor&apos;s map, request and layer values will be shown on this screen.</source>
        <translation>Karte, Anforderung und Ebenenwerte des Ausbilders werden auf diesem Bildschirm gezeigt.</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="582"/>
        <source>Exported %1.png, .tif and .json with the visual and IR views (_visual, _ir)</source>
        <translation>%1.png, .tif und .json mit Sicht- und IR-Bild (_visual, _ir) exportiert</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="601"/>
        <source>Open DEM</source>
        <translation>DGM öffnen</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="602"/>
        <source>DEMs (*.dt0 *.dt1 *.dt2 *.hgt *.zip *.tif *.tiff *.vrt);;All files (*)</source>
        <translation>DGM (*.dt0 *.dt1 *.dt2 *.hgt *.zip *.tif *.tiff *.vrt);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="606"/>
        <source>DEM not opened</source>
        <translation>DGM nicht geöffnet</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="608"/>
        <source>Cannot open DEM</source>
        <translation>DGM kann nicht geöffnet werden</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="611"/>
        <source>Feature files (optional)</source>
        <translation>Objektdateien (optional)</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="612"/>
        <source>Features (*.gpkg *.shp *.geojson *.json *.osm *.pbf *.gz *.sqlite);;All files (*)</source>
        <translation>Objekte (*.gpkg *.shp *.geojson *.json *.osm *.pbf *.gz *.sqlite);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="306"/>
        <source>Scene not loaded</source>
        <translation>Szene nicht geladen</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/MainWindow.cpp" line="57"/>
        <source>%1 + %n feature file(s)</source>
        <translation>
            <numerusform>%1 + %n Objektdatei</numerusform>
            <numerusform>%1 + %n Objektdateien</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="59"/>
        <location filename="../app/MainWindow.cpp" line="185"/>
        <source>default scene</source>
        <translation>Standardszene</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="132"/>
        <source>Cancelling…</source>
        <translation>Wird abgebrochen…</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="173"/>
        <source>The radar mode table could not be read: %1</source>
        <translation>Die Radarmodustabelle konnte nicht gelesen werden: %1</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="253"/>
        <source>&amp;History strip</source>
        <translation>&amp;Verlaufsleiste</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="297"/>
        <source>Cannot open %1: %2</source>
        <translation>%1 kann nicht geöffnet werden: %2</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="303"/>
        <source>Cannot open scene</source>
        <translation>Szene kann nicht geöffnet werden</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="317"/>
        <source>Opening %1 instead.</source>
        <translation>Stattdessen wird %1 geöffnet.</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="321"/>
        <source>No scene could be opened</source>
        <translation>Keine Szene konnte geöffnet werden</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="357"/>
        <source>Showing %1 instead.</source>
        <translation>Stattdessen wird %1 gezeigt.</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="354"/>
        <source>Snapshots cannot run: %1</source>
        <translation>Aufnahmen können nicht laufen: %1</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="365"/>
        <location filename="../app/MainWindow.cpp" line="468"/>
        <source>sarsnap — %1</source>
        <translation>sarsnap — %1</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="366"/>
        <source>Scene %1: %2 features</source>
        <translation>Szene %1: %2 Objekte</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="395"/>
        <source>No scene is loaded yet.</source>
        <translation>Noch ist keine Szene geladen.</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="420"/>
        <source>Snapshot in %1 ms (%2 stages reused)</source>
        <translation>Aufnahme in %1 ms (%2 Stufen wiederverwendet)</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="517"/>
        <source>Session saved to %1</source>
        <translation>Sitzung gespeichert in %1</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="521"/>
        <source>Cannot save session</source>
        <translation>Sitzung kann nicht gespeichert werden</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="544"/>
        <source>Cannot load session</source>
        <translation>Sitzung kann nicht geladen werden</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="553"/>
        <source>There is no snapshot to export yet.</source>
        <translation>Es gibt noch keine Aufnahme zum Exportieren.</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="583"/>
        <source>Exported %1.png, .tif and .json</source>
        <translation>%1.png, .tif und .json exportiert</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="588"/>
        <source>Cannot export</source>
        <translation>Export nicht möglich</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="595"/>
        <source>Open scene</source>
        <translation>Szene öffnen</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="595"/>
        <source>Scene manifests (*.json)</source>
        <translation>Szenenmanifeste (*.json)</translation>
    </message>
</context>
<context>
    <name>sarsnap::app::NoisePage</name>
    <message>
        <location filename="../app/panels/workbench/NoisePage.cpp" line="25"/>
        <source>Rayleigh speckle by radar mode. Pick a mode by its row. Every row&apos;s sigma and threshold can be edited: the current mode&apos;s become the request&apos;s own noise values (%1 and %2); another row&apos;s become the request&apos;s copy of the mode table (radarModes, bold), used when that mode is chosen and saved with the session.</source>
        <translation>Rayleigh-Speckle je Radarmodus. Einen Modus über seine Zeile wählen. Sigma und Schwelle jeder Zeile sind änderbar: die des aktuellen Modus werden die eigenen Rauschwerte der Anforderung (%1 und %2); die einer anderen Zeile werden die Kopie der Modustabelle in der Anforderung (radarModes, fett), verwendet, sobald dieser Modus gewählt wird, und mit der Sitzung gespeichert.</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/NoisePage.cpp" line="41"/>
        <source>Use the mode&apos;s values</source>
        <translation>Werte des Modus verwenden</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/NoisePage.cpp" line="42"/>
        <source>Sigma and threshold back to the radar mode&apos;s (-1 in the request)</source>
        <translation>Sigma und Schwelle zurück auf die des Radarmodus (-1 in der Anforderung)</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/NoisePage.cpp" line="50"/>
        <source>Reset the other modes</source>
        <translation>Andere Modi zurücksetzen</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/NoisePage.cpp" line="52"/>
        <source>The other rows back to the radar-mode file&apos;s values (no radarModes in the request)</source>
        <translation>Die anderen Zeilen zurück auf die Werte der Radarmodus-Datei (keine radarModes in der Anforderung)</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/NoisePage.cpp" line="60"/>
        <source>Seed</source>
        <translation>Startwert</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/NoisePage.cpp" line="72"/>
        <source>Noise added (last snapshot) against the Rayleigh density</source>
        <translation>Hinzugefügtes Rauschen (letzter Schnappschuss) gegen die Rayleigh-Dichte</translation>
    </message>
</context>
<context>
    <name>sarsnap::app::PerspectivePanel</name>
    <message>
        <location filename="../app/panels/PerspectivePanel.cpp" line="37"/>
        <source>Polygons:</source>
        <translation>Polygone:</translation>
    </message>
    <message>
        <location filename="../app/panels/PerspectivePanel.cpp" line="45"/>
        <source>Triangle budget of the visual database&apos;s terrain (AVTS: 4,000)</source>
        <translation>Dreiecksbudget des Geländes der Sichtdatenbank (AVTS: 4.000)</translation>
    </message>
    <message>
        <location filename="../app/panels/PerspectivePanel.cpp" line="47"/>
        <source>Radar terrain:</source>
        <translation>Radargelände:</translation>
    </message>
    <message>
        <location filename="../app/panels/PerspectivePanel.cpp" line="50"/>
        <source>High density (full DEM, SAR-only features)</source>
        <translation>Hohe Dichte (volles DGM, Objekte nur für SAR)</translation>
    </message>
    <message>
        <location filename="../app/panels/PerspectivePanel.cpp" line="51"/>
        <source>Correlated (this mesh, visual features)</source>
        <translation>Korreliert (dieses Netz, Sichtobjekte)</translation>
    </message>
    <message>
        <location filename="../app/panels/PerspectivePanel.cpp" line="53"/>
        <source>Smooth edges</source>
        <translation>Kanten glätten</translation>
    </message>
    <message>
        <location filename="../app/panels/PerspectivePanel.cpp" line="56"/>
        <source>4x multisampling in VTK&apos;s framebuffer; about halves the frame rate with software OpenGL</source>
        <translation>4-faches Multisampling im Framebuffer von VTK; halbiert mit Software-OpenGL etwa die Bildrate</translation>
    </message>
    <message>
        <location filename="../app/panels/PerspectivePanel.cpp" line="58"/>
        <source>Return to ownship</source>
        <translation>Zurück zum eigenen Flugzeug</translation>
    </message>
    <message>
        <location filename="../app/panels/PerspectivePanel.cpp" line="137"/>
        <source>Building the visual database&apos;s terrain (%1 polygons)...</source>
        <translation>Gelände der Sichtdatenbank wird erstellt (%1 Polygone)...</translation>
    </message>
    <message>
        <location filename="../app/panels/PerspectivePanel.cpp" line="166"/>
        <source>No out-the-window view: %1</source>
        <translation>Keine Außensicht: %1</translation>
    </message>
    <message>
        <location filename="../app/panels/PerspectivePanel.cpp" line="171"/>
        <source>%1 terrain triangles (budget %2), %3 buildings; terrain error against the DEM: max %4 m, RMS %5 m (in the patch %6 / %7 m); prepared in %8 ms</source>
        <translation>%1 Geländedreiecke (Budget %2), %3 Gebäude; Geländefehler gegenüber dem DGM: max. %4 m, RMS %5 m (im Patch %6 / %7 m); vorbereitet in %8 ms</translation>
    </message>
</context>
<context>
    <name>sarsnap::app::PresetBar</name>
    <message>
        <location filename="../app/panels/workbench/PresetBar.cpp" line="28"/>
        <source>Apply</source>
        <translation>Anwenden</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/PresetBar.cpp" line="34"/>
        <source>Load…</source>
        <translation>Laden…</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/PresetBar.cpp" line="36"/>
        <source>Load preset</source>
        <translation>Voreinstellung laden</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/PresetBar.cpp" line="36"/>
        <location filename="../app/panels/workbench/PresetBar.cpp" line="44"/>
        <source>Preset JSON (*.json)</source>
        <translation>Voreinstellung JSON (*.json)</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/PresetBar.cpp" line="39"/>
        <source>Save as…</source>
        <translation>Speichern unter…</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/PresetBar.cpp" line="42"/>
        <location filename="../app/panels/workbench/PresetBar.cpp" line="44"/>
        <source>Save preset</source>
        <translation>Voreinstellung speichern</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/PresetBar.cpp" line="42"/>
        <source>Preset name:</source>
        <translation>Name der Voreinstellung:</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/PresetBar.cpp" line="47"/>
        <source>Reset all sections</source>
        <translation>Alle Abschnitte zurücksetzen</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/PresetBar.cpp" line="69"/>
        <source>%1 (built-in, read-only)</source>
        <translation>%1 (eingebaut, schreibgeschützt)</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/PresetBar.cpp" line="111"/>
        <source>no preset named %1</source>
        <translation>keine Voreinstellung namens %1</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/PresetBar.cpp" line="168"/>
        <source>no preset (based on %1)</source>
        <translation>keine Voreinstellung (auf Basis von %1)</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/PresetBar.cpp" line="170"/>
        <source>Preset: %1%2 · params %3</source>
        <translation>Voreinstellung: %1%2 · Parameter %3</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/PresetBar.cpp" line="171"/>
        <source> (edited)</source>
        <translation> (bearbeitet)</translation>
    </message>
</context>
<context>
    <name>sarsnap::app::PresetsPage</name>
    <message>
        <location filename="../app/panels/workbench/PresetsPage.cpp" line="16"/>
        <source>A preset is a named set of the request&apos;s effect sections (plan view, shadows, incidence, brightening, far shore, blur, noise) as a JSON file. The built-in presets are read-only.</source>
        <translation>Eine Vorgabe ist ein benannter Satz der Effektabschnitte der Anforderung (Draufsicht, Schatten, Einfall, Aufhellung, fernes Ufer, Unschärfe, Rauschen) als JSON-Datei. Die eingebauten Vorgaben sind schreibgeschützt.</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/PresetsPage.cpp" line="20"/>
        <source>The preset&apos;s name and the hash of the effective parameters (noise resolved for the mode) are stored with each snapshot (its JSON summary) and shown in the history&apos;s variant list; equal hashes mean equal simulation parameters. A session saved with File &gt; Save session reproduces the image byte for byte with sarsnap-cli snapshot --params FILE.</source>
        <translation>Der Name der Vorgabe und der Hash der wirksamen Parameter (Rauschen für den Modus aufgelöst) werden mit jeder Aufnahme (ihrer JSON-Zusammenfassung) gespeichert und in der Variantenliste des Verlaufs gezeigt; gleiche Hashes bedeuten gleiche Simulationsparameter. Eine mit Datei &gt; Sitzung speichern gesicherte Sitzung erzeugt mit sarsnap-cli snapshot --params DATEI dasselbe Bild Byte für Byte.</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/PresetsPage.cpp" line="24"/>
        <source>Parameter sweep…</source>
        <translation>Parameterstudie…</translation>
    </message>
</context>
<context>
    <name>sarsnap::app::RadarModeTableModel</name>
    <message>
        <location filename="../app/panels/workbench/RadarModeTableModel.cpp" line="31"/>
        <source>(not in the mode table)</source>
        <translation>(nicht in der Modustabelle)</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/RadarModeTableModel.cpp" line="85"/>
        <source>mode</source>
        <translation>Modus</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/RadarModeTableModel.cpp" line="86"/>
        <source>sigma</source>
        <translation>Sigma</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/RadarModeTableModel.cpp" line="87"/>
        <source>threshold</source>
        <translation>Schwelle</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/RadarModeTableModel.cpp" line="88"/>
        <source>description</source>
        <translation>Beschreibung</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/RadarModeTableModel.cpp" line="131"/>
        <location filename="../app/panels/workbench/RadarModeTableModel.cpp" line="132"/>
        <source>the mode&apos;s value</source>
        <translation>der Wert des Modus</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/RadarModeTableModel.cpp" line="131"/>
        <source>the request&apos;s own value (the mode&apos;s is %1)</source>
        <translation>der eigene Wert der Anforderung (der des Modus ist %1)</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/RadarModeTableModel.cpp" line="132"/>
        <source>the request&apos;s own value</source>
        <translation>der eigene Wert der Anforderung</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/RadarModeTableModel.cpp" line="134"/>
        <source>the request&apos;s value for this mode (radarModes)</source>
        <translation>der Wert der Anforderung für diesen Modus (radarModes)</translation>
    </message>
</context>
<context>
    <name>sarsnap::app::RequestModel</name>
    <message>
        <location filename="../app/RequestModel.cpp" line="35"/>
        <source>The scene&apos;s request breaks a rule: %1</source>
        <translation>Die Anforderung der Szene verletzt eine Regel: %1</translation>
    </message>
    <message>
        <location filename="../app/RequestModel.cpp" line="101"/>
        <source>Not applied: %1</source>
        <translation>Nicht übernommen: %1</translation>
    </message>
    <message>
        <location filename="../app/RequestModel.cpp" line="124"/>
        <source>Not applied: range %1 nmi, bearing %2° are not a position</source>
        <translation>Nicht übernommen: Entfernung %1 NM, Peilung %2° ergeben keine Position</translation>
    </message>
</context>
<context>
    <name>sarsnap::app::RequestPanel</name>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="40"/>
        <source>Allowed: %1</source>
        <translation>Erlaubt: %1</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="61"/>
        <source>Basemap</source>
        <translation>Grundkarte</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="66"/>
        <source>Dim the terrain and features under the map symbols</source>
        <translation>Gelände und Objekte unter den Kartensymbolen abdunkeln</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="82"/>
        <source> nmi</source>
        <translation> NM</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="85"/>
        <source>Ground range from the ownship to the patch centre</source>
        <translation>Bodenentfernung vom eigenen Flugzeug zur Patchmitte</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="93"/>
        <source>True bearing from the ownship to the patch centre</source>
        <translation>Rechtweisende Peilung vom eigenen Flugzeug zur Patchmitte</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="94"/>
        <source> ft</source>
        <translation> ft</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="94"/>
        <source>Ownship altitude, feet above mean sea level</source>
        <translation>Flughöhe des eigenen Flugzeugs in Fuß über mittlerem Meeresspiegel</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="95"/>
        <source>Ownship true heading</source>
        <translation>Rechtweisender Steuerkurs des eigenen Flugzeugs</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="96"/>
        <source>Patch centre latitude (WGS84)</source>
        <translation>Breite der Patchmitte (WGS84)</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="97"/>
        <source>Patch centre longitude (WGS84)</source>
        <translation>Länge der Patchmitte (WGS84)</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="101"/>
        <source>Patch size (field of view side)</source>
        <translation>Patchgröße (Seitenlänge des Bildfelds)</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="104"/>
        <location filename="../app/panels/RequestPanel.cpp" line="272"/>
        <source>%1 x %1</source>
        <translation>%1 × %1</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="105"/>
        <source>Snapshot size in pixels</source>
        <translation>Größe der Aufnahme in Pixeln</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="111"/>
        <source>Accuracy preset: the 1989 report&apos;s approximations up to the reference path</source>
        <translation>Genauigkeitsstufe: von den Näherungen des Berichts von 1989 bis zum Referenzverfahren</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="122"/>
        <source>&amp;Range</source>
        <translation>&amp;Entfernung</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="123"/>
        <source>&amp;Bearing</source>
        <translation>&amp;Peilung</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="124"/>
        <source>&amp;Scale</source>
        <translation>&amp;Maßstab</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="125"/>
        <source>&amp;Grid</source>
        <translation>&amp;Raster</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="126"/>
        <source>&amp;Altitude</source>
        <translation>&amp;Flughöhe</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="127"/>
        <source>&amp;Heading</source>
        <translation>&amp;Kurs</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="128"/>
        <source>Patch lat.</source>
        <translation>Patch-Breite</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="129"/>
        <source>Patch lon.</source>
        <translation>Patch-Länge</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="130"/>
        <source>&amp;Fidelity</source>
        <translation>&amp;Genauigkeit</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="143"/>
        <source>Request snapshot</source>
        <translation>Aufnahme anfordern</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="144"/>
        <source>Simulate a SAR snapshot of the patch (F5)</source>
        <translation>Eine SAR-Aufnahme des Patches simulieren (F5)</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="146"/>
        <location filename="../app/panels/RequestPanel.cpp" line="231"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="148"/>
        <source>Stop the running snapshot; the previous one stays (Esc)</source>
        <translation>Laufende Aufnahme anhalten; die vorige bleibt (Esc)</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="152"/>
        <location filename="../app/panels/RequestPanel.cpp" line="234"/>
        <source>idle</source>
        <translation>bereit</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="183"/>
        <source>%1, %2</source>
        <translation>%1, %2</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="184"/>
        <source>%1  elevation %2 m</source>
        <translation>%1  Geländehöhe %2 m</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="184"/>
        <source>%1  (off the DEM)</source>
        <translation>%1  (außerhalb des DGM)</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="241"/>
        <source>%1… %p %</source>
        <translation>%1… %p %</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="246"/>
        <location filename="../app/panels/RequestPanel.cpp" line="248"/>
        <source>Cancelling…</source>
        <translation>Wird abgebrochen…</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="291"/>
        <source>Ownship %1, %2 · %3 · heading %4</source>
        <translation>Eigenes Flugzeug %1, %2 · %3 · Kurs %4</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="295"/>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="295"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="296"/>
        <source>%1 MB</source>
        <translation>%1 MB</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="297"/>
        <source>Estimate on this workstation: about %1, %2 of layers</source>
        <translation>Schätzung auf diesem Arbeitsplatz: etwa %1, %2 an Ebenen</translation>
    </message>
    <message>
        <location filename="../app/panels/RequestPanel.cpp" line="301"/>
        <source>From the README&apos;s bench (default scene, 20 nmi, two cores), times %1 as measured by this workstation&apos;s own snapshots at this preset; a heavy request can be cancelled (Esc)</source>
        <translation>Aus dem Benchmark des README (Standardszene, 20 nmi, zwei Kerne), mal %1 nach den eigenen Aufnahmen dieses Arbeitsplatzes mit dieser Voreinstellung; eine aufwendige Anfrage lässt sich abbrechen (Esc)</translation>
    </message>
</context>
<context>
    <name>sarsnap::app::SarPanel</name>
    <message>
        <location filename="../app/panels/SarPanel.cpp" line="51"/>
        <source>Allowed: %1</source>
        <translation>Erlaubt: %1</translation>
    </message>
    <message>
        <location filename="../app/panels/SarPanel.cpp" line="77"/>
        <source>Stale — request changed</source>
        <translation>Veraltet — Anforderung geändert</translation>
    </message>
    <message>
        <location filename="../app/panels/SarPanel.cpp" line="78"/>
        <source>The request has changed since this image was made. Request a new snapshot (F5) or recall a history entry.</source>
        <translation>Die Anforderung hat sich seit diesem Bild geändert. Neue Aufnahme anfordern (F5) oder einen Verlaufseintrag aufrufen.</translation>
    </message>
    <message>
        <location filename="../app/panels/SarPanel.cpp" line="95"/>
        <source>Layer</source>
        <translation>Ebene</translation>
    </message>
    <message>
        <location filename="../app/panels/SarPanel.cpp" line="98"/>
        <source>Which layer of the snapshot to show</source>
        <translation>Welche Ebene der Aufnahme angezeigt wird</translation>
    </message>
    <message>
        <location filename="../app/panels/SarPanel.cpp" line="110"/>
        <source>Receiver gain: right is brighter (grey levels added before the slope; the report&apos;s LUT moves its x-intercept left)</source>
        <translation>Empfängerverstärkung: nach rechts heller (Graustufen vor der Steigung addiert; die LUT des Berichts verschiebt ihren x-Achsenabschnitt nach links)</translation>
    </message>
    <message>
        <location filename="../app/panels/SarPanel.cpp" line="115"/>
        <source>Reset</source>
        <translation>Zurücksetzen</translation>
    </message>
    <message>
        <location filename="../app/panels/SarPanel.cpp" line="116"/>
        <source>Gain 0, slope 1: the image as simulated</source>
        <translation>Verstärkung 0, Steigung 1: das Bild wie simuliert</translation>
    </message>
    <message>
        <location filename="../app/panels/SarPanel.cpp" line="123"/>
        <source>Contrast: the LUT&apos;s slope, displayed levels per input level</source>
        <translation>Kontrast: die Steigung der LUT, angezeigte Stufen je Eingangsstufe</translation>
    </message>
    <message>
        <location filename="../app/panels/SarPanel.cpp" line="124"/>
        <source>Gain</source>
        <translation>Verstärkung</translation>
    </message>
    <message>
        <location filename="../app/panels/SarPanel.cpp" line="128"/>
        <source>Contrast</source>
        <translation>Kontrast</translation>
    </message>
    <message>
        <location filename="../app/panels/SarPanel.cpp" line="141"/>
        <source>Radar mode: sets the speckle (Rayleigh noise) scale</source>
        <translation>Radarmodus: bestimmt die Stärke des Speckle (Rayleigh-Rauschen)</translation>
    </message>
    <message>
        <location filename="../app/panels/SarPanel.cpp" line="142"/>
        <source>Noise scale sigma in grey levels (standard deviation 0.655 sigma)</source>
        <translation>Rauschskala Sigma in Graustufen (Standardabweichung 0,655 Sigma)</translation>
    </message>
    <message>
        <location filename="../app/panels/SarPanel.cpp" line="143"/>
        <location filename="../app/panels/SarPanel.cpp" line="146"/>
        <source>from mode</source>
        <translation>vom Modus</translation>
    </message>
    <message>
        <location filename="../app/panels/SarPanel.cpp" line="144"/>
        <source>Use the radar mode&apos;s sigma (the box shows the value in use)</source>
        <translation>Das Sigma des Radarmodus verwenden (das Feld zeigt den verwendeten Wert)</translation>
    </message>
    <message>
        <location filename="../app/panels/SarPanel.cpp" line="145"/>
        <source>No noise below this intensity (shadow, water, roads)</source>
        <translation>Kein Rauschen unterhalb dieser Intensität (Schatten, Wasser, Straßen)</translation>
    </message>
    <message>
        <location filename="../app/panels/SarPanel.cpp" line="147"/>
        <source>Use the radar mode&apos;s threshold (the box shows the value in use)</source>
        <translation>Die Schwelle des Radarmodus verwenden (das Feld zeigt den verwendeten Wert)</translation>
    </message>
    <message>
        <location filename="../app/panels/SarPanel.cpp" line="151"/>
        <source>Noise seed: the same seed gives the same speckle</source>
        <translation>Rausch-Startwert: gleicher Startwert, gleiches Speckle</translation>
    </message>
    <message>
        <location filename="../app/panels/SarPanel.cpp" line="152"/>
        <source>Mode</source>
        <translation>Modus</translation>
    </message>
    <message>
        <location filename="../app/panels/SarPanel.cpp" line="155"/>
        <source>Noise σ</source>
        <translation>Rauschen σ</translation>
    </message>
    <message>
        <location filename="../app/panels/SarPanel.cpp" line="159"/>
        <source>Threshold</source>
        <translation>Schwelle</translation>
    </message>
    <message>
        <location filename="../app/panels/SarPanel.cpp" line="163"/>
        <source>Seed</source>
        <translation>Startwert</translation>
    </message>
    <message>
        <location filename="../app/panels/SarPanel.cpp" line="202"/>
        <source>%1 (sigma %2): %3</source>
        <translation>%1 (Sigma %2): %3</translation>
    </message>
    <message>
        <location filename="../app/panels/SarPanel.cpp" line="216"/>
        <source>&lt;b&gt;%1&lt;/b&gt; · %2&lt;br&gt;patch %3, %4 · range %5 at %6&lt;br&gt;scale %7 · %8 · heading %9 · %10 preset · %11</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; · %2&lt;br&gt;Patch %3, %4 · Entfernung %5 bei %6&lt;br&gt;Maßstab %7 · %8 · Kurs %9 · Stufe %10 · %11</translation>
    </message>
    <message>
        <location filename="../app/panels/SarPanel.cpp" line="231"/>
        <source>No snapshot yet: press Request (F5)</source>
        <translation>Noch keine Aufnahme: Anfordern drücken (F5)</translation>
    </message>
    <message>
        <location filename="../app/panels/SarPanel.cpp" line="233"/>
        <source>No image</source>
        <translation>Kein Bild</translation>
    </message>
    <message>
        <location filename="../app/panels/SarPanel.cpp" line="375"/>
        <source>range %1  azimuth %2 from the line of sight</source>
        <translation>Entfernung %1  Azimut %2 zur Sichtlinie</translation>
    </message>
    <message>
        <location filename="../app/panels/SarPanel.cpp" line="382"/>
        <source>final %1  reflectivity %2  elevation %3 m  height %4 m  %5  I.N %6</source>
        <translation>Endbild %1  Reflektivität %2  Gelände %3 m  Objekthöhe %4 m  %5  I·N %6</translation>
    </message>
    <message>
        <location filename="../app/panels/SarPanel.cpp" line="387"/>
        <source>lit</source>
        <translation>beleuchtet</translation>
    </message>
    <message>
        <location filename="../app/panels/SarPanel.cpp" line="387"/>
        <source>shadow</source>
        <translation>Schatten</translation>
    </message>
    <message>
        <location filename="../app/panels/SarPanel.cpp" line="389"/>
        <source>row %1 col %2  %3, %4  %5
%6</source>
        <translation>Zeile %1 Spalte %2  %3, %4  %5
%6</translation>
    </message>
</context>
<context>
    <name>sarsnap::app::SessionAutosave</name>
    <message>
        <location filename="../app/SessionAutosave.cpp" line="135"/>
        <source>Cannot autosave the session to %1: %2</source>
        <translation>Sitzung kann nicht automatisch in %1 gespeichert werden: %2</translation>
    </message>
</context>
<context>
    <name>sarsnap::app::ShadowPage</name>
    <message>
        <location filename="../app/panels/workbench/ShadowPage.cpp" line="28"/>
        <source>A preset of the accuracy knobs below, as a starting point</source>
        <translation>Eine Vorgabe der Genauigkeitsregler unten, als Ausgangspunkt</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/ShadowPage.cpp" line="35"/>
        <source>Start from preset</source>
        <translation>Ausgehend von Vorgabe</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/ShadowPage.cpp" line="36"/>
        <source>Intervening rays</source>
        <translation>Strahlen über Zwischengelände</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/ShadowPage.cpp" line="37"/>
        <source>Intrapatch grid</source>
        <translation>Raster im Ausschnitt</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/ShadowPage.cpp" line="38"/>
        <source>parallel (the report&apos;s columns)</source>
        <translation>parallel (die Spalten des Berichts)</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/ShadowPage.cpp" line="38"/>
        <source>radial (rays from the radar)</source>
        <translation>radial (Strahlen vom Radar)</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/ShadowPage.cpp" line="39"/>
        <source>radial in row order (fast, the default)</source>
        <translation>radial zeilenweise (schnell, Vorgabe)</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/ShadowPage.cpp" line="40"/>
        <source>Sweep</source>
        <translation>Abtastung</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/ShadowPage.cpp" line="41"/>
        <source>The report&apos;s range-only distance in the sweep&apos;s tangent</source>
        <translation>Die reine Entfernungsdistanz des Berichts im Tangens der Abtastung</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/ShadowPage.cpp" line="42"/>
        <source>Earth curvature with refraction</source>
        <translation>Erdkrümmung mit Refraktion</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/ShadowPage.cpp" line="43"/>
        <source>k-factor</source>
        <translation>k-Faktor</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/ShadowPage.cpp" line="44"/>
        <source>Ray samples per DEM post</source>
        <translation>Strahlproben je DEM-Stützpunkt</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/ShadowPage.cpp" line="45"/>
        <source>Plan-view supersampling</source>
        <translation>Überabtastung der Draufsicht</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/ShadowPage.cpp" line="46"/>
        <source>Material texture (SAR only)</source>
        <translation>Materialtextur (nur SAR)</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/ShadowPage.cpp" line="47"/>
        <source>Terrain normals continuous across DEM post lines</source>
        <translation>Geländenormalen stetig über DEM-Stützpunktlinien</translation>
    </message>
    <message>
        <location filename="../app/panels/workbench/ShadowPage.cpp" line="49"/>
        <source>&lt;b&gt;Shadow smoothing kernel&lt;/b&gt; (low-pass on the shadow mask before it is merged)</source>
        <translation>&lt;b&gt;Schattenglättungskern&lt;/b&gt; (Tiefpass auf der Schattenmaske vor dem Zusammenführen)</translation>
    </message>
</context>
<context>
    <name>sarsnap::app::SnapshotController</name>
    <message>
        <location filename="../app/SnapshotController.cpp" line="44"/>
        <source>No scene is loaded.</source>
        <translation>Keine Szene geladen.</translation>
    </message>
    <message>
        <location filename="../app/SnapshotController.cpp" line="66"/>
        <source>geometry</source>
        <translation>Geometrie</translation>
    </message>
    <message>
        <location filename="../app/SnapshotController.cpp" line="67"/>
        <source>plan view</source>
        <translation>Draufsicht</translation>
    </message>
    <message>
        <location filename="../app/SnapshotController.cpp" line="68"/>
        <source>shadows</source>
        <translation>Schatten</translation>
    </message>
    <message>
        <location filename="../app/SnapshotController.cpp" line="69"/>
        <source>incidence</source>
        <translation>Einfall</translation>
    </message>
    <message>
        <location filename="../app/SnapshotController.cpp" line="70"/>
        <source>blur and noise</source>
        <translation>Unschärfe und Rauschen</translation>
    </message>
    <message>
        <location filename="../app/SnapshotController.cpp" line="71"/>
        <source>done</source>
        <translation>fertig</translation>
    </message>
</context>
<context>
    <name>sarsnap::app::SweepDialog</name>
    <message>
        <location filename="../app/panels/SweepDialog.cpp" line="28"/>
        <source>Parameter sweep</source>
        <translation>Parameterstudie</translation>
    </message>
    <message>
        <location filename="../app/panels/SweepDialog.cpp" line="31"/>
        <source>Every combination of the values below on the current request and seed (as sarsnap-cli sweep): each image, a labelled contact sheet and a CSV of statistics and differences from the base run. One FIELD=V1,V2,... per line, e.g. farShore.pixels=1,3,5 or noise.sigma=5,10,20.</source>
        <translation>Jede Kombination der Werte unten auf der aktuellen Anforderung und dem Startwert (wie sarsnap-cli sweep): jedes Bild, ein beschrifteter Kontaktabzug und eine CSV mit Statistiken und Abweichungen vom Basislauf. Ein FELD=W1,W2,... je Zeile, z. B. farShore.pixels=1,3,5 oder noise.sigma=5,10,20.</translation>
    </message>
    <message>
        <location filename="../app/panels/SweepDialog.cpp" line="41"/>
        <source>Vary</source>
        <translation>Variieren</translation>
    </message>
    <message>
        <location filename="../app/panels/SweepDialog.cpp" line="45"/>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <location filename="../app/panels/SweepDialog.cpp" line="47"/>
        <source>Sweep output folder</source>
        <translation>Ausgabeordner der Parameterstudie</translation>
    </message>
    <message>
        <location filename="../app/panels/SweepDialog.cpp" line="52"/>
        <source>Output folder</source>
        <translation>Ausgabeordner</translation>
    </message>
    <message>
        <location filename="../app/panels/SweepDialog.cpp" line="55"/>
        <source>Run</source>
        <translation>Starten</translation>
    </message>
    <message>
        <location filename="../app/panels/SweepDialog.cpp" line="56"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location filename="../app/panels/SweepDialog.cpp" line="96"/>
        <source>No scene is loaded.</source>
        <translation>Keine Szene geladen.</translation>
    </message>
    <message>
        <location filename="../app/panels/SweepDialog.cpp" line="107"/>
        <source>Not started: %1</source>
        <translation>Nicht gestartet: %1</translation>
    </message>
    <message>
        <location filename="../app/panels/SweepDialog.cpp" line="112"/>
        <source>Not started: the output folder %1 cannot be made</source>
        <translation>Nicht gestartet: der Ausgabeordner %1 kann nicht angelegt werden</translation>
    </message>
    <message>
        <location filename="../app/panels/SweepDialog.cpp" line="121"/>
        <source>Running…</source>
        <translation>Läuft…</translation>
    </message>
    <message>
        <location filename="../app/panels/SweepDialog.cpp" line="141"/>
        <source>Cancelling…</source>
        <translation>Wird abgebrochen…</translation>
    </message>
    <message>
        <location filename="../app/panels/SweepDialog.cpp" line="151"/>
        <source>Cancelled; the images written so far stay in %1.</source>
        <translation>Abgebrochen; die bisher geschriebenen Bilder bleiben in %1.</translation>
    </message>
    <message>
        <location filename="../app/panels/SweepDialog.cpp" line="156"/>
        <source>Failed: %1</source>
        <translation>Fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location filename="../app/panels/SweepDialog.cpp" line="162"/>
        <source>%1 runs in %2 s; %3 and sweep.csv in %4</source>
        <translation>%1 Läufe in %2 s; %3 und sweep.csv in %4</translation>
    </message>
</context>
<context>
    <name>sarsnap::app::ThermalEditor</name>
    <message>
        <location filename="../app/panels/ThermalEditor.cpp" line="74"/>
        <source>material</source>
        <translation>Material</translation>
    </message>
    <message>
        <location filename="../app/panels/ThermalEditor.cpp" line="74"/>
        <source>albedo</source>
        <translation>Albedo</translation>
    </message>
    <message>
        <location filename="../app/panels/ThermalEditor.cpp" line="74"/>
        <source>emissivity</source>
        <translation>Emissionsgrad</translation>
    </message>
    <message>
        <location filename="../app/panels/ThermalEditor.cpp" line="74"/>
        <source>k W/(m K)</source>
        <translation>k W/(m K)</translation>
    </message>
    <message>
        <location filename="../app/panels/ThermalEditor.cpp" line="74"/>
        <source>ρc MJ/(m³ K)</source>
        <translation>ρc MJ/(m³ K)</translation>
    </message>
    <message>
        <location filename="../app/panels/ThermalEditor.cpp" line="75"/>
        <source>evaporative</source>
        <translation>Verdunstung</translation>
    </message>
    <message>
        <location filename="../app/panels/ThermalEditor.cpp" line="75"/>
        <source>water swing K</source>
        <translation>Wasser-Schwankung K</translation>
    </message>
    <message>
        <location filename="../app/panels/ThermalEditor.cpp" line="79"/>
        <source>Reset to the file&apos;s values</source>
        <translation>Auf die Werte der Datei zurücksetzen</translation>
    </message>
    <message>
        <location filename="../app/panels/ThermalEditor.cpp" line="92"/>
        <source>The thermal table could not be read: %1</source>
        <translation>Die Wärmetabelle konnte nicht gelesen werden: %1</translation>
    </message>
    <message>
        <location filename="../app/panels/ThermalEditor.cpp" line="94"/>
        <source>The IR sensor&apos;s thermal table per material (%1). An edit overrides that material in the request (environment.thermal), checked against the same ranges as the file: it is saved with the session and sarsnap-cli reproduces it. Bold cells are overridden. The preview shows the IR view of the last snapshot&apos;s patch at the request&apos;s time and weather (white hot, automatic level and gain); the Sensors tab shows it beside the SAR and visual views.</source>
        <translation>Die Wärmetabelle des IR-Sensors je Material (%1). Eine Änderung überschreibt dieses Material in der Anforderung (environment.thermal) und wird mit denselben Bereichen wie die Datei geprüft: Sie wird mit der Sitzung gespeichert, und sarsnap-cli reproduziert sie. Fette Zellen sind überschrieben. Die Vorschau zeigt die IR-Ansicht des Gebiets der letzten Aufnahme zur Zeit und zum Wetter der Anforderung (weiß heiß, automatische Helligkeit und Verstärkung); der Reiter Sensoren zeigt sie neben der SAR- und der Sichtansicht.</translation>
    </message>
    <message>
        <location filename="../app/panels/ThermalEditor.cpp" line="190"/>
        <location filename="../app/panels/ThermalEditor.cpp" line="219"/>
        <source>No IR preview: %1</source>
        <translation>Keine IR-Vorschau: %1</translation>
    </message>
    <message>
        <location filename="../app/panels/ThermalEditor.cpp" line="194"/>
        <source>Computing the IR view…</source>
        <translation>IR-Ansicht wird berechnet…</translation>
    </message>
    <message>
        <location filename="../app/panels/ThermalEditor.cpp" line="228"/>
        <source>IR view in %1 ms: surface %2 to %3 K</source>
        <translation>IR-Ansicht in %1 ms: Oberfläche %2 bis %3 K</translation>
    </message>
</context>
<context>
    <name>sarsnap::app::WorkbenchPanel</name>
    <message>
        <location filename="../app/panels/WorkbenchPanel.cpp" line="74"/>
        <source>Presets</source>
        <translation>Voreinstellungen</translation>
    </message>
    <message>
        <location filename="../app/panels/WorkbenchPanel.cpp" line="74"/>
        <source>Far shore</source>
        <translation>Fernes Ufer</translation>
    </message>
    <message>
        <location filename="../app/panels/WorkbenchPanel.cpp" line="74"/>
        <source>Brightening</source>
        <translation>Aufhellung</translation>
    </message>
    <message>
        <location filename="../app/panels/WorkbenchPanel.cpp" line="75"/>
        <source>Blur</source>
        <translation>Unschärfe</translation>
    </message>
    <message>
        <location filename="../app/panels/WorkbenchPanel.cpp" line="75"/>
        <source>Incidence</source>
        <translation>Einfall</translation>
    </message>
    <message>
        <location filename="../app/panels/WorkbenchPanel.cpp" line="75"/>
        <source>Noise</source>
        <translation>Rauschen</translation>
    </message>
    <message>
        <location filename="../app/panels/WorkbenchPanel.cpp" line="76"/>
        <source>Shadows, fidelity</source>
        <translation>Schatten, Genauigkeit</translation>
    </message>
    <message>
        <location filename="../app/panels/WorkbenchPanel.cpp" line="85"/>
        <source>IR materials</source>
        <translation>IR-Materialien</translation>
    </message>
    <message>
        <location filename="../app/panels/WorkbenchPanel.cpp" line="95"/>
        <source>Reset section</source>
        <translation>Abschnitt zurücksetzen</translation>
    </message>
    <message>
        <location filename="../app/panels/WorkbenchPanel.cpp" line="97"/>
        <source>This section&apos;s parameters back to the base preset&apos;s values</source>
        <translation>Die Parameter dieses Abschnitts auf die Werte der Basis-Voreinstellung zurücksetzen</translation>
    </message>
    <message>
        <location filename="../app/panels/WorkbenchPanel.cpp" line="118"/>
        <source>No snapshot yet: request one (F5); every edit here re-runs it.</source>
        <translation>Noch kein Schnappschuss: einen anfordern (F5); jede Änderung hier rechnet ihn neu.</translation>
    </message>
    <message>
        <location filename="../app/panels/WorkbenchPanel.cpp" line="206"/>
        <source>Not applied (the last good image stays): %1</source>
        <translation>Nicht übernommen (das letzte gültige Bild bleibt): %1</translation>
    </message>
    <message>
        <location filename="../app/panels/WorkbenchPanel.cpp" line="245"/>
        <source>%1 %2 ms</source>
        <translation>%1 %2 ms</translation>
    </message>
    <message>
        <location filename="../app/panels/WorkbenchPanel.cpp" line="247"/>
        <source>Re-ran: %1. Reused: %2. Total %3 ms.</source>
        <translation>Neu berechnet: %1. Wiederverwendet: %2. Gesamt %3 ms.</translation>
    </message>
    <message>
        <location filename="../app/panels/WorkbenchPanel.cpp" line="248"/>
        <source>nothing</source>
        <translation>nichts</translation>
    </message>
    <message>
        <location filename="../app/panels/WorkbenchPanel.cpp" line="251"/>
        <source>Preset %6 · params %7
Mode %1, seed %2, %3 px, blur kernel %4, sigma %5</source>
        <translation>Voreinstellung %6 · Parameter %7
Modus %1, Startwert %2, %3 px, Unschärfekern %4, Sigma %5</translation>
    </message>
    <message>
        <location filename="../app/panels/WorkbenchPanel.cpp" line="257"/>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <location filename="../app/panels/WorkbenchPanel.cpp" line="290"/>
        <source>IR (white hot, automatic gain)</source>
        <translation>IR (weiß heiß, automatische Verstärkung)</translation>
    </message>
    <message>
        <location filename="../app/panels/WorkbenchPanel.cpp" line="293"/>
        <source>current</source>
        <translation>aktuell</translation>
    </message>
</context>
<context>
    <name>sarsnap::ui::CurveEditor</name>
    <message>
        <location filename="../widgets/CurveEditor.cpp" line="31"/>
        <source>Presets…</source>
        <translation>Voreinstellungen…</translation>
    </message>
    <message>
        <location filename="../widgets/CurveEditor.cpp" line="32"/>
        <source>linear in incidence angle</source>
        <translation>linear im Einfallswinkel</translation>
    </message>
    <message>
        <location filename="../widgets/CurveEditor.cpp" line="33"/>
        <source>sqrt (default)</source>
        <translation>Wurzel (Standard)</translation>
    </message>
    <message>
        <location filename="../widgets/CurveEditor.cpp" line="34"/>
        <source>report&apos;s PROM (8-bit, accentuates small angles)</source>
        <translation>PROM des Berichts (8 Bit, betont kleine Winkel)</translation>
    </message>
    <message>
        <location filename="../widgets/CurveEditor.cpp" line="35"/>
        <source>cos-law (I.N)</source>
        <translation>Kosinusgesetz (I.N)</translation>
    </message>
    <message>
        <location filename="../widgets/CurveEditor.cpp" line="36"/>
        <source>Lambert-like (I.N²)</source>
        <translation>Lambert-artig (I.N²)</translation>
    </message>
    <message>
        <location filename="../widgets/CurveEditor.cpp" line="37"/>
        <source>Replace the TLU by a preset</source>
        <translation>Die TLU durch eine Vorlage ersetzen</translation>
    </message>
    <message>
        <location filename="../widgets/CurveEditor.cpp" line="39"/>
        <source>The TLU: k2 I.N across (0..1), the table&apos;s value up. Drag a point to change it.</source>
        <translation>Die TLU: k2 I.N nach rechts (0..1), der Tabellenwert nach oben. Einen Punkt ziehen, um ihn zu ändern.</translation>
    </message>
    <message>
        <location filename="../widgets/CurveEditor.cpp" line="41"/>
        <source>Resulting brightness Ro/Ri = k1 + TLU(k2 sin(grazing)) on flat ground, against grazing angle</source>
        <translation>Resultierende Helligkeit Ro/Ri = k1 + TLU(k2 sin(Streifwinkel)) auf ebenem Grund über dem Streifwinkel</translation>
    </message>
    <message>
        <location filename="../widgets/CurveEditor.cpp" line="44"/>
        <source>input</source>
        <translation>Eingabe</translation>
    </message>
    <message>
        <location filename="../widgets/CurveEditor.cpp" line="44"/>
        <source>value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <location filename="../widgets/CurveEditor.cpp" line="52"/>
        <source>TLU (drag the points)</source>
        <translation>TLU (Punkte ziehen)</translation>
    </message>
    <message>
        <location filename="../widgets/CurveEditor.cpp" line="54"/>
        <source>Brightness against grazing angle</source>
        <translation>Helligkeit über dem Streifwinkel</translation>
    </message>
</context>
<context>
    <name>sarsnap::ui::GainHistogram</name>
    <message>
        <location filename="../widgets/GainHistogram.cpp" line="15"/>
        <source>Histogram of the image (grey bars) with the gain curve over it (yellow): input level across, displayed level up. Levels left of the curve&apos;s foot show black, right of its top white.</source>
        <translation>Histogramm des Bildes (graue Balken) mit der Verstärkungskurve darüber (gelb): Eingangsstufe nach rechts, angezeigte Stufe nach oben. Stufen links vom Fuß der Kurve erscheinen schwarz, rechts von ihrem oberen Ende weiß.</translation>
    </message>
</context>
<context>
    <name>sarsnap::ui::KernelEditor</name>
    <message>
        <location filename="../widgets/KernelEditor.cpp" line="29"/>
        <source>Rows (along range)</source>
        <translation>Zeilen (in Entfernung)</translation>
    </message>
    <message>
        <location filename="../widgets/KernelEditor.cpp" line="30"/>
        <source>Columns (along azimuth)</source>
        <translation>Spalten (in Azimut)</translation>
    </message>
    <message>
        <location filename="../widgets/KernelEditor.cpp" line="31"/>
        <source>Size</source>
        <translation>Größe</translation>
    </message>
    <message>
        <location filename="../widgets/KernelEditor.cpp" line="36"/>
        <source>Replace the kernel by a preset</source>
        <translation>Den Kern durch eine Vorlage ersetzen</translation>
    </message>
    <message>
        <location filename="../widgets/KernelEditor.cpp" line="38"/>
        <source>Normalise</source>
        <translation>Normieren</translation>
    </message>
    <message>
        <location filename="../widgets/KernelEditor.cpp" line="39"/>
        <source>Scale the weights so that they sum to 1</source>
        <translation>Die Gewichte so skalieren, dass ihre Summe 1 ist</translation>
    </message>
    <message>
        <location filename="../widgets/KernelEditor.cpp" line="89"/>
        <source>Presets…</source>
        <translation>Voreinstellungen…</translation>
    </message>
    <message>
        <location filename="../widgets/KernelEditor.cpp" line="168"/>
        <source>%1 × %2 weights, sum %3</source>
        <translation>%1 × %2 Gewichte, Summe %3</translation>
    </message>
</context>
<context>
    <name>sarsnap::ui::LinkedViews</name>
    <message>
        <location filename="../widgets/LinkedViews.cpp" line="197"/>
        <source>%1: not computed yet</source>
        <translation>%1: noch nicht berechnet</translation>
    </message>
    <message>
        <location filename="../widgets/LinkedViews.cpp" line="217"/>
        <source>%1 over %2 (%3 %)</source>
        <translation>%1 über %2 (%3 %)</translation>
    </message>
    <message>
        <location filename="../widgets/LinkedViews.cpp" line="230"/>
        <source>%1 | %2</source>
        <translation>%1 | %2</translation>
    </message>
</context>
<context>
    <name>sarsnap::ui::MapView</name>
    <message>
        <location filename="../widgets/MapView.cpp" line="40"/>
        <source>Left click: place the patch. Drag the aircraft to move the ownship. Wheel or +/-: zoom. Right drag or arrow keys: pan.</source>
        <translation>Linksklick: Patch setzen. Flugzeug ziehen: eigenes Flugzeug verschieben. Mausrad oder +/-: Zoom. Rechts ziehen oder Pfeiltasten: verschieben.</translation>
    </message>
    <message>
        <location filename="../widgets/MapPainter.cpp" line="99"/>
        <source>%1 nmi</source>
        <translation>%1 NM</translation>
    </message>
    <message>
        <location filename="../widgets/MapPainter.cpp" line="146"/>
        <location filename="../widgets/MapPainter.cpp" line="201"/>
        <source>limit %1</source>
        <translation>Grenze %1</translation>
    </message>
    <message>
        <location filename="../widgets/MapPainter.cpp" line="240"/>
        <source>N</source>
        <translation>N</translation>
    </message>
</context>
<context>
    <name>sarsnap::ui::NoiseHistogram</name>
    <message>
        <location filename="../widgets/NoiseHistogram.cpp" line="14"/>
        <source>Histogram of the noise added to each pixel that got noise (grey bars, as a density) and the Rayleigh density for the sigma in use (yellow).</source>
        <translation>Histogramm des Rauschens, das jedes verrauschte Pixel erhielt (graue Balken, als Dichte), und die Rayleigh-Dichte für das verwendete Sigma (gelb).</translation>
    </message>
    <message>
        <location filename="../widgets/NoiseHistogram.cpp" line="67"/>
        <source>no pixel got noise</source>
        <translation>kein Pixel erhielt Rauschen</translation>
    </message>
    <message>
        <location filename="../widgets/NoiseHistogram.cpp" line="67"/>
        <source>no noise (sigma 0)</source>
        <translation>kein Rauschen (Sigma 0)</translation>
    </message>
    <message>
        <location filename="../widgets/NoiseHistogram.cpp" line="95"/>
        <source>0 .. %1 grey levels; %2 pixels, mean %3 (Rayleigh: %4)</source>
        <translation>0 .. %1 Graustufen; %2 Pixel, Mittel %3 (Rayleigh: %4)</translation>
    </message>
</context>
<context>
    <name>sarsnap::ui::PerspectiveView</name>
    <message>
        <location filename="../widgets/PerspectiveView.cpp" line="19"/>
        <source>Left drag: orbit about the patch; wheel: closer or farther</source>
        <translation>Links ziehen: um den Patch kreisen; Mausrad: näher oder weiter</translation>
    </message>
    <message>
        <location filename="../widgets/PerspectiveView.cpp" line="62"/>
        <source>Drawn by VTK in an OpenGL widget</source>
        <translation>Von VTK in einem OpenGL-Widget gezeichnet</translation>
    </message>
    <message>
        <location filename="../widgets/PerspectiveView.cpp" line="62"/>
        <source>Drawn by VTK in an OpenGL widget (%1)</source>
        <translation>Von VTK in einem OpenGL-Widget gezeichnet (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/PerspectiveView.cpp" line="64"/>
        <source>Drawn by VTK offscreen and read back (no OpenGL widget)</source>
        <translation>Von VTK außerhalb des Bildschirms gezeichnet und zurückgelesen (kein OpenGL-Widget)</translation>
    </message>
    <message>
        <location filename="../widgets/PerspectiveView.cpp" line="65"/>
        <source>Drawn by VTK offscreen and read back: no OpenGL widget (%1)</source>
        <translation>Von VTK außerhalb des Bildschirms gezeichnet und zurückgelesen: kein OpenGL-Widget (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/PerspectiveView.cpp" line="114"/>
        <source>No OpenGL display for the view</source>
        <translation>Keine OpenGL-Anzeige für die Ansicht</translation>
    </message>
    <message>
        <location filename="../widgets/PerspectiveView.cpp" line="114"/>
        <source>No scene yet</source>
        <translation>Noch keine Szene</translation>
    </message>
</context>
<context>
    <name>sarsnap::ui::PsfPreview</name>
    <message>
        <location filename="../widgets/PsfPreview.cpp" line="13"/>
        <source>Point-spread function: what one bright pixel becomes under each kernel (weights normalised to sum 1); rows along range, columns along azimuth. The kernel in use at the current squint is framed.</source>
        <translation>Punktbildfunktion: was aus einem hellen Pixel unter jedem Kern wird (Gewichte auf Summe 1 normiert); Zeilen in Entfernung, Spalten in Azimut. Der beim aktuellen Schielwinkel verwendete Kern ist umrahmt.</translation>
    </message>
    <message>
        <location filename="../widgets/PsfPreview.cpp" line="73"/>
        <source>%1 × %2, peak %3</source>
        <translation>%1 × %2, Spitze %3</translation>
    </message>
    <message>
        <location filename="../widgets/PsfPreview.cpp" line="76"/>
        <source>no valid kernel</source>
        <translation>kein gültiger Kern</translation>
    </message>
</context>
<context>
    <name>sarsnap::ui::SarView</name>
    <message>
        <location filename="../widgets/SarView.cpp" line="32"/>
        <source>SAR snapshot, line of sight up (far range at the top). Wheel or +/-: zoom; drag: pan; 0: fit.</source>
        <translation>SAR-Aufnahme, Sichtlinie nach oben (ferner Rand oben). Mausrad oder +/-: Zoom; Ziehen: Verschieben; 0: Einpassen.</translation>
    </message>
    <message>
        <location filename="../widgets/SarView.cpp" line="33"/>
        <source>No snapshot yet: press Request (F5)</source>
        <translation>Noch keine Aufnahme: Anfordern drücken (F5)</translation>
    </message>
    <message>
        <location filename="../widgets/SarView.cpp" line="82"/>
        <source>radar look</source>
        <translation>Radarblick</translation>
    </message>
    <message>
        <location filename="../widgets/SarView.cpp" line="183"/>
        <source>STALE: the request changed after this image</source>
        <translation>VERALTET: die Anforderung hat sich nach diesem Bild geändert</translation>
    </message>
    <message>
        <location filename="../widgets/SarView.cpp" line="229"/>
        <source>range nmi</source>
        <translation>Entfernung NM</translation>
    </message>
    <message>
        <location filename="../widgets/SarView.cpp" line="231"/>
        <source>far %1 nmi</source>
        <translation>fern %1 NM</translation>
    </message>
    <message>
        <location filename="../widgets/SarView.cpp" line="232"/>
        <source>near %1 nmi</source>
        <translation>nah %1 NM</translation>
    </message>
    <message>
        <location filename="../widgets/SarView.cpp" line="83"/>
        <source>radar look %1° true</source>
        <translation>Radarblick %1° rw</translation>
    </message>
    <message>
        <location filename="../widgets/SarView.cpp" line="253"/>
        <source>%1 km</source>
        <translation>%1 km</translation>
    </message>
    <message>
        <location filename="../widgets/SarView.cpp" line="254"/>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
</context>
<context>
    <name>sarsnap::ui::SquintDial</name>
    <message>
        <location filename="../widgets/SquintDial.cpp" line="14"/>
        <source>Squint (angle between the look direction and the heading, folded into 0..90°; 90° is broadside): below the first threshold the large kernel blurs, up to the second the small one, above it none. The needle is the current squint.</source>
        <translation>Schielwinkel (Winkel zwischen Blickrichtung und Steuerkurs, auf 0..90° gefaltet; 90° ist seitwärts): unter der ersten Schwelle verwischt der große Kern, bis zur zweiten der kleine, darüber keiner. Die Nadel zeigt den aktuellen Schielwinkel.</translation>
    </message>
    <message>
        <location filename="../widgets/SquintDial.cpp" line="51"/>
        <source>large</source>
        <translation>groß</translation>
    </message>
    <message>
        <location filename="../widgets/SquintDial.cpp" line="52"/>
        <source>small</source>
        <translation>klein</translation>
    </message>
    <message>
        <location filename="../widgets/SquintDial.cpp" line="53"/>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <location filename="../widgets/SquintDial.cpp" line="77"/>
        <source>squint %1°</source>
        <translation>Schielwinkel %1°</translation>
    </message>
</context>
</TS>
