<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>QObject</name>
    <message>
        <location filename="../app/MainWindow.cpp" line="51"/>
        <source>default scene</source>
        <translation>Standardszene</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <location filename="../app/main.cpp" line="44"/>
        <source>SAR snapshot simulation workstation</source>
        <translation>Arbeitsplatz zur Simulation von SAR-Aufnahmen</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="47"/>
        <source>User interface language (de, en).</source>
        <translation>Sprache der Bedienoberfläche (de, en).</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="48"/>
        <source>Open the embedded default scene, not the last session.</source>
        <translation>Die eingebaute Standardszene öffnen, nicht die letzte Sitzung.</translation>
    </message>
    <message>
        <location filename="../app/main.cpp" line="51"/>
        <source>Scene manifest to open</source>
        <translation>Zu öffnendes Szenenmanifest</translation>
    </message>
</context>
<context>
    <name>sarsnap::app::MainWindow</name>
    <message>
        <location filename="../app/MainWindow.cpp" line="78"/>
        <source>sarsnap</source>
        <translation>sarsnap</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="90"/>
        <source>Simulating snapshot…</source>
        <translation>Simuliere Aufnahme…</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="101"/>
        <source>Snapshot cancelled; the previous one stays on screen</source>
        <translation>Aufnahme abgebrochen; die vorige bleibt angezeigt</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="106"/>
        <source>Snapshot refused</source>
        <translation>Aufnahme abgelehnt</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="139"/>
        <source>Patch centre latitude (WGS84)</source>
        <translation>Breite der Patchmitte (WGS84)</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="140"/>
        <source>Patch centre longitude (WGS84)</source>
        <translation>Länge der Patchmitte (WGS84)</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="143"/>
        <source> nmi</source>
        <translation> NM</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="143"/>
        <source>Ground range from the ownship to the patch centre (limit 40 nmi)</source>
        <translation>Bodenentfernung vom eigenen Flugzeug zur Patchmitte (Grenze 40 NM)</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="144"/>
        <source>True bearing from the ownship to the patch centre</source>
        <translation>Rechtweisende Peilung vom eigenen Flugzeug zur Patchmitte</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="145"/>
        <source> ft</source>
        <translation> ft</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="145"/>
        <source>Ownship altitude, feet above mean sea level</source>
        <translation>Flughöhe des eigenen Flugzeugs in Fuß über mittlerem Meeresspiegel</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="146"/>
        <source>Ownship true heading</source>
        <translation>Rechtweisender Steuerkurs des eigenen Flugzeugs</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="148"/>
        <location filename="../app/MainWindow.cpp" line="424"/>
        <source>%1 nmi</source>
        <translation>%1 NM</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="149"/>
        <source>Patch size (field of view side)</source>
        <translation>Patchgröße (Seitenlänge des Bildfelds)</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="151"/>
        <location filename="../app/MainWindow.cpp" line="430"/>
        <source>%1 x %1</source>
        <translation>%1 × %1</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="152"/>
        <source>Snapshot size in pixels</source>
        <translation>Größe der Aufnahme in Pixeln</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="155"/>
        <source>Accuracy preset: the 1989 report&apos;s approximations up to the reference path</source>
        <translation>Genauigkeitsstufe: von den Näherungen des Berichts von 1989 bis zum Referenzverfahren</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="158"/>
        <source>Patch latitude</source>
        <translation>Patch-Breite</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="159"/>
        <source>Patch longitude</source>
        <translation>Patch-Länge</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="160"/>
        <source>Range</source>
        <translation>Entfernung</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="161"/>
        <source>Bearing</source>
        <translation>Peilung</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="162"/>
        <source>Scale</source>
        <translation>Maßstab</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="163"/>
        <source>Grid</source>
        <translation>Raster</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="164"/>
        <source>Ownship altitude</source>
        <translation>Flughöhe</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="165"/>
        <source>Heading</source>
        <translation>Steuerkurs</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="166"/>
        <source>Fidelity</source>
        <translation>Genauigkeit</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="175"/>
        <source>Request snapshot</source>
        <translation>Aufnahme anfordern</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="176"/>
        <source>Simulate a SAR snapshot of the patch (F5)</source>
        <translation>Eine SAR-Aufnahme des Patches simulieren (F5)</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="177"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="179"/>
        <source>Stop the running snapshot; the previous one stays (Esc)</source>
        <translation>Laufende Aufnahme anhalten; die vorige bleibt (Esc)</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="193"/>
        <source>Final image</source>
        <translation>Endbild</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="193"/>
        <source>Reflectivity</source>
        <translation>Reflektivität</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="193"/>
        <source>Elevation</source>
        <translation>Geländehöhe</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="193"/>
        <source>Shadow mask</source>
        <translation>Schattenmaske</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="193"/>
        <source>Incidence (I.N)</source>
        <translation>Einfall (I·N)</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="194"/>
        <source>Which layer of the snapshot to show</source>
        <translation>Welche Ebene der Aufnahme angezeigt wird</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="198"/>
        <source>Receiver gain: the input level shown as black (the LUT&apos;s x-intercept)</source>
        <translation>Empfängerverstärkung: der als Schwarz gezeigte Eingangswert (Achsenabschnitt der LUT)</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="199"/>
        <source>Receiver gain slope: output levels per input level</source>
        <translation>Steigung der Empfängerverstärkung: Ausgangsstufen je Eingangsstufe</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="201"/>
        <source>Layer</source>
        <translation>Ebene</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="203"/>
        <source>Gain</source>
        <translation>Verstärkung</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="205"/>
        <source>Slope</source>
        <translation>Steigung</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="212"/>
        <source>Radar mode: sets the speckle (Rayleigh noise) scale</source>
        <translation>Radarmodus: bestimmt die Stärke des Speckle (Rayleigh-Rauschen)</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="213"/>
        <source>Noise scale sigma in grey levels (standard deviation 0.655 sigma); -1: the mode&apos;s</source>
        <translation>Rauschparameter Sigma in Graustufen (Standardabweichung 0,655 Sigma); -1: der des Modus</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="215"/>
        <source>No noise below this intensity (shadow, water, roads); -1: the mode&apos;s</source>
        <translation>Kein Rauschen unter dieser Intensität (Schatten, Wasser, Straßen); -1: die des Modus</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="220"/>
        <source>Noise seed: the same seed gives the same image</source>
        <translation>Startwert des Rauschens: gleicher Startwert, gleiches Bild</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="222"/>
        <source>Mode</source>
        <translation>Modus</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="224"/>
        <source>Noise sigma</source>
        <translation>Rausch-Sigma</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="226"/>
        <source>Threshold</source>
        <translation>Schwelle</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="228"/>
        <source>Seed</source>
        <translation>Startwert</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="236"/>
        <source>SAR</source>
        <translation>SAR</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="246"/>
        <source>History</source>
        <translation>Verlauf</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="254"/>
        <source>This session&apos;s snapshots; select one to recall it</source>
        <translation>Die Aufnahmen dieser Sitzung; zum Abrufen eine auswählen</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="285"/>
        <source>The ownship would be %1 nmi from the patch; the limit is %2 nmi. It was not moved.</source>
        <translation>Das eigene Flugzeug wäre %1 NM vom Patch entfernt; die Grenze ist %2 NM. Es wurde nicht verschoben.</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="295"/>
        <source>%1, %2  elevation %3 m</source>
        <translation>%1, %2  Höhe %3 m</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="296"/>
        <source>%1, %2  (off the DEM)</source>
        <translation>%1, %2  (außerhalb des DGM)</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="311"/>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="312"/>
        <source>&amp;Open scene…</source>
        <translation>Szene ö&amp;ffnen…</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="314"/>
        <source>Open a scene manifest (JSON)</source>
        <translation>Ein Szenenmanifest (JSON) öffnen</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="315"/>
        <source>Open &amp;DEM…</source>
        <translation>&amp;DGM öffnen…</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="315"/>
        <source>Open a bare DEM, with optional feature files</source>
        <translation>Ein reines DGM öffnen, wahlweise mit Objektdateien</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="316"/>
        <source>Open &amp;default scene</source>
        <translation>&amp;Standardszene öffnen</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="317"/>
        <source>The embedded default scene generated by sarsnap</source>
        <translation>Die von sarsnap erzeugte eingebaute Standardszene</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="318"/>
        <source>&amp;Recent scenes</source>
        <translation>&amp;Zuletzt geöffnete Szenen</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="321"/>
        <source>&amp;Save session…</source>
        <translation>Sitzung &amp;speichern…</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="322"/>
        <source>Save session</source>
        <translation>Sitzung speichern</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="322"/>
        <location filename="../app/MainWindow.cpp" line="327"/>
        <source>Request JSON (*.json)</source>
        <translation>Anforderungs-JSON (*.json)</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="326"/>
        <source>&amp;Load session…</source>
        <translation>Sitzung &amp;laden…</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="327"/>
        <source>Load session</source>
        <translation>Sitzung laden</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="330"/>
        <source>&amp;Export snapshot…</source>
        <translation>Aufnahme &amp;exportieren…</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="331"/>
        <source>Export snapshot</source>
        <translation>Aufnahme exportieren</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="332"/>
        <source>PNG image (*.png);;GeoTIFF (*.tif)</source>
        <translation>PNG-Bild (*.png);;GeoTIFF (*.tif)</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="337"/>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="340"/>
        <source>&amp;Snapshot</source>
        <translation>&amp;Aufnahme</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="341"/>
        <source>&amp;Request snapshot</source>
        <translation>Aufnahme &amp;anfordern</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="343"/>
        <source>&amp;Cancel snapshot</source>
        <translation>Aufnahme a&amp;bbrechen</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="347"/>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="348"/>
        <source>&amp;Trainee view</source>
        <translation>&amp;Schüleransicht</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="351"/>
        <source>Full-screen SAR display with only gain and zoom; hides the map and coordinates</source>
        <translation>SAR-Anzeige im Vollbild nur mit Verstärkung und Zoom; Karte und Koordinaten verborgen</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="352"/>
        <source>&amp;Fit snapshot</source>
        <translation>Aufnahme &amp;einpassen</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="357"/>
        <source>Loading %1…</source>
        <translation>Lade %1…</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="666"/>
        <source>Open DEM</source>
        <translation>DGM öffnen</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="667"/>
        <source>DEMs (*.dt0 *.dt1 *.dt2 *.hgt *.zip *.tif *.tiff *.vrt);;All files (*)</source>
        <translation>DGM (*.dt0 *.dt1 *.dt2 *.hgt *.zip *.tif *.tiff *.vrt);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="670"/>
        <source>Feature files (optional)</source>
        <translation>Objektdateien (optional)</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="670"/>
        <source>Features (*.gpkg *.shp *.geojson *.json *.osm *.pbf *.gz *.sqlite);;All files (*)</source>
        <translation>Objekte (*.gpkg *.shp *.geojson *.json *.osm *.pbf *.gz *.sqlite);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="377"/>
        <source>Scene not loaded</source>
        <translation>Szene nicht geladen</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="379"/>
        <source>Cannot open scene</source>
        <translation>Szene kann nicht geöffnet werden</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="404"/>
        <source>sarsnap — %1</source>
        <translation>sarsnap — %1</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="405"/>
        <source>Scene %1: %2 features</source>
        <translation>Szene %1: %2 Objekte</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="442"/>
        <source>Ownship %1, %2, %3 ft, heading %4°</source>
        <translation>Eigenes Flugzeug %1, %2, %3 ft, Steuerkurs %4°</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="482"/>
        <source>Range %1 nmi exceeds the %2 nmi limit of the radar; the patch was not moved.</source>
        <translation>Die Entfernung %1 NM überschreitet die Radargrenze von %2 NM; der Patch wurde nicht verschoben.</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="498"/>
        <source>That patch would be %1 nmi from the ownship; the limit is %2 nmi. It was not moved.</source>
        <translation>Dieser Patch wäre %1 NM vom eigenen Flugzeug entfernt; die Grenze ist %2 NM. Er wurde nicht verschoben.</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="518"/>
        <source>No scene is loaded yet.</source>
        <translation>Noch ist keine Szene geladen.</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="532"/>
        <source>#%1 %2 nmi</source>
        <translation>#%1 %2 NM</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="533"/>
        <source>%1, %2  scale %3 nmi  %4 ms</source>
        <translation>%1, %2  Maßstab %3 NM  %4 ms</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="544"/>
        <source>Snapshot in %1 ms (%2 stages reused)</source>
        <translation>Aufnahme in %1 ms (%2 Stufen wiederverwendet)</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="569"/>
        <source>final %1  reflectivity %2  elevation %3 m  height %4 m  %5  I.N %6</source>
        <translation>Endbild %1  Reflektivität %2  Gelände %3 m  Objekthöhe %4 m  %5  I·N %6</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="574"/>
        <source>lit</source>
        <translation>beleuchtet</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="574"/>
        <source>shadow</source>
        <translation>Schatten</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="581"/>
        <source>row %1 col %2  %3, %4  ground range %5 nmi
%6</source>
        <translation>Zeile %1 Spalte %2  %3, %4  Bodenentfernung %5 NM
%6</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="610"/>
        <source>Session saved to %1</source>
        <translation>Sitzung gespeichert in %1</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="613"/>
        <source>Cannot save session</source>
        <translation>Sitzung kann nicht gespeichert werden</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="632"/>
        <source>Cannot load session</source>
        <translation>Sitzung kann nicht geladen werden</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="640"/>
        <source>There is no snapshot to export yet.</source>
        <translation>Es gibt noch keine Aufnahme zum Exportieren.</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="650"/>
        <source>Exported %1.png, .tif and .json</source>
        <translation>%1.png, .tif und .json exportiert</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="653"/>
        <source>Cannot export</source>
        <translation>Export nicht möglich</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="660"/>
        <source>Open scene</source>
        <translation>Szene öffnen</translation>
    </message>
    <message>
        <location filename="../app/MainWindow.cpp" line="660"/>
        <source>Scene manifests (*.json)</source>
        <translation>Szenenmanifeste (*.json)</translation>
    </message>
</context>
<context>
    <name>sarsnap::app::SnapshotController</name>
    <message>
        <location filename="../app/SnapshotController.cpp" line="29"/>
        <source>No scene is loaded.</source>
        <translation>Keine Szene geladen.</translation>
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
        <location filename="../widgets/MapView.cpp" line="157"/>
        <location filename="../widgets/MapView.cpp" line="204"/>
        <source>%1 nmi</source>
        <translation>%1 NM</translation>
    </message>
    <message>
        <location filename="../widgets/MapView.cpp" line="194"/>
        <source>N</source>
        <translation>N</translation>
    </message>
</context>
<context>
    <name>sarsnap::ui::SarView</name>
    <message>
        <location filename="../widgets/SarView.cpp" line="19"/>
        <source>SAR snapshot, line of sight up. Wheel or +/-: zoom; drag: pan; 0: fit.</source>
        <translation>SAR-Aufnahme, Sichtlinie nach oben. Mausrad oder +/-: Zoom; Ziehen: verschieben; 0: einpassen.</translation>
    </message>
    <message>
        <location filename="../widgets/SarView.cpp" line="73"/>
        <source>No snapshot yet: press Request (F5)</source>
        <translation>Noch keine Aufnahme: Anfordern drücken (F5)</translation>
    </message>
</context>
</TS>
