<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es" sourcelanguage="en">
<context>
    <name>AutoExtract</name>
    <message>
        <source>Merging collinear segments</source>
        <translation>Uniendo segmentos alineados</translation>
    </message>
    <message>
        <source>Finding the three directions</source>
        <translation>Buscando las tres direcciones</translation>
    </message>
    <message>
        <source>Estimating the lens distortion</source>
        <translation>Estimando la distorsión del objetivo</translation>
    </message>
    <message>
        <source>Fitting the vanishing points</source>
        <translation>Ajustando los puntos de fuga</translation>
    </message>
    <message>
        <source>Calibrating the camera</source>
        <translation>Calibrando la cámara</translation>
    </message>
    <message>
        <source>Finishing</source>
        <translation>Terminando</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Hecho</translation>
    </message>
    <message>
        <source>Minimum segment length</source>
        <translation>Longitud mínima de segmento</translation>
    </message>
    <message>
        <source>Shorter segments are ignored (px)</source>
        <translation>Los segmentos más cortos se ignoran (px)</translation>
    </message>
    <message>
        <source>Merge: slope tolerance</source>
        <translation>Unión: tolerancia de pendiente</translation>
    </message>
    <message>
        <source>Collinear pieces are joined within this angle (°)</source>
        <translation>Los trozos alineados se unen dentro de este ángulo (°)</translation>
    </message>
    <message>
        <source>Merge: orthogonal distance</source>
        <translation>Unión: distancia ortogonal</translation>
    </message>
    <message>
        <source>… and this distance from each other&apos;s line (px)</source>
        <translation>… y a esta distancia de la recta del otro (px)</translation>
    </message>
    <message>
        <source>Merge: largest gap</source>
        <translation>Unión: hueco máximo</translation>
    </message>
    <message>
        <source>… and this gap along the line (px)</source>
        <translation>… y con este hueco a lo largo de la recta (px)</translation>
    </message>
    <message>
        <source>Clustering: endpoint σ</source>
        <translation>Agrupamiento: σ de los extremos</translation>
    </message>
    <message>
        <source>Endpoint σ behind the adaptive inlier threshold (px)</source>
        <translation>σ de los extremos en que se basa el umbral adaptativo de inliers (px)</translation>
    </message>
    <message>
        <source>Clustering: min. inlier angle</source>
        <translation>Agrupamiento: ángulo mín. de inlier</translation>
    </message>
    <message>
        <source>Floor of the inlier angle threshold (°)</source>
        <translation>Mínimo del umbral angular de inliers (°)</translation>
    </message>
    <message>
        <source>Direction support length</source>
        <translation>Longitud de apoyo de una dirección</translation>
    </message>
    <message>
        <source>A direction needs two segments at least this long (px)</source>
        <translation>Una dirección necesita dos segmentos de al menos esta longitud (px)</translation>
    </message>
    <message>
        <source>Detection resolution</source>
        <translation>Resolución de detección</translation>
    </message>
    <message>
        <source>Segments are detected on the pyramid level whose longer side is at most this (px)</source>
        <translation>Los segmentos se detectan en el nivel de la pirámide cuyo lado mayor no supera este valor (px)</translation>
    </message>
    <message>
        <source>Triplet search samples</source>
        <translation>Muestras de la búsqueda de tripletes</translation>
    </message>
    <message>
        <source>Minimal samples of the orthogonal-triplet search</source>
        <translation>Muestras mínimas de la búsqueda de tripletes ortogonales</translation>
    </message>
    <message>
        <source>Parameters (tick to set by hand)</source>
        <translation>Parámetros (marque para fijarlos a mano)</translation>
    </message>
    <message>
        <source>Set by hand (unticked: chosen automatically)</source>
        <translation>Fijado a mano (sin marcar: elegido automáticamente)</translation>
    </message>
    <message>
        <source>Estimate lens distortion (k1, k2)</source>
        <translation>Estimar la distorsión del objetivo (k1, k2)</translation>
    </message>
    <message>
        <source>Replace the lines of</source>
        <translation>Sustituir las líneas de</translation>
    </message>
    <message>
        <source>Extract lines automatically</source>
        <translation>Extraer líneas automáticamente</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <source>Not run yet.</source>
        <translation>Todavía no se ha ejecutado.</translation>
    </message>
    <message>
        <source>Reading the photo and detecting segments</source>
        <translation>Leyendo la foto y detectando segmentos</translation>
    </message>
    <message>
        <source>{step}… {seconds} s</source>
        <translation>{step}… {seconds} s</translation>
    </message>
    <message>
        <source>The extraction failed unexpectedly: {error}</source>
        <translation>La extracción falló de forma inesperada: {error}</translation>
    </message>
    <message>
        <source>Found {per}; outliers {outliers} (of {segments} segments) in {s} s.</source>
        <translation>Encontradas {per}; atípicas {outliers} (de {segments} segmentos) en {s} s.</translation>
    </message>
    <message>
        <source>{icon} {message}</source>
        <translation>{icon} {message}</translation>
    </message>
    <message>
        <source>Cancelled; the lines were not changed.</source>
        <translation>Cancelado; las líneas no se han cambiado.</translation>
    </message>
</context>
<context>
    <name>CameraPanel</name>
    <message>
        <source>Automatic</source>
        <translation>Automático</translation>
    </message>
    <message>
        <source>3-VP when the three VPs are finite and well conditioned, else 2-VP</source>
        <translation>3 puntos de fuga cuando los tres son finitos y están bien condicionados; si no, 2</translation>
    </message>
    <message>
        <source>3-VP</source>
        <translation>3 puntos de fuga</translation>
    </message>
    <message>
        <source>Principal point = orthocentre of the VP triangle</source>
        <translation>Punto principal = ortocentro del triángulo de puntos de fuga</translation>
    </message>
    <message>
        <source>2-VP</source>
        <translation>2 puntos de fuga</translation>
    </message>
    <message>
        <source>Principal point at the image centre (or the locked one); focal from two VPs</source>
        <translation>Punto principal en el centro de la imagen (o el fijado); focal a partir de dos puntos de fuga</translation>
    </message>
    <message>
        <source>3-VP (orthocentre of the VP triangle)</source>
        <translation>3 puntos de fuga (ortocentro del triángulo)</translation>
    </message>
    <message>
        <source>2-VP (principal point assumed)</source>
        <translation>2 puntos de fuga (punto principal supuesto)</translation>
    </message>
    <message>
        <source>known intrinsics (locked)</source>
        <translation>parámetros internos conocidos (fijados)</translation>
    </message>
    <message>
        <source>Axis</source>
        <translation>Acimut</translation>
    </message>
    <message>
        <source>Tilt</source>
        <translation>Inclinación</translation>
    </message>
    <message>
        <source>Swing</source>
        <translation>Giro</translation>
    </message>
    <message>
        <source>{unknown} ({reason})</source>
        <translation>{unknown} ({reason})</translation>
    </message>
    <message>
        <source>left {left}, right {right} px</source>
        <translation>izquierda {left}, derecha {right} px</translation>
    </message>
    <message>
        <source>{text} ({position})</source>
        <translation>{text} ({position})</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>desconocido</translation>
    </message>
    <message>
        <source>Sensor width, to give the focal length in mm (0 = unknown)</source>
        <translation>Anchura del sensor, para dar la distancia focal en mm (0 = desconocida)</translation>
    </message>
    <message>
        <source>known</source>
        <translation>conocida</translation>
    </message>
    <message>
        <source>Height of the horizon (the camera&apos;s eye level) where it crosses the photo&apos;s left and right edges, in undistorted pixels from the top row, with σ; the dotted lines on the photo are its 95 % band</source>
        <translation>Altura de la línea de horizonte (la altura del ojo de la cámara) donde corta los bordes izquierdo y derecho de la foto, en píxeles sin distorsión desde la fila superior, con σ; las líneas de puntos sobre la foto son su banda del 95 %</translation>
    </message>
    <message>
        <source>Use calibration…</source>
        <translation>Usar calibración…</translation>
    </message>
    <message>
        <source>Use a camera profile written by &apos;sv3dvision calibrate&apos;: its focal length, principal point, k1 and k2 with their covariance, propagated</source>
        <translation>Usar un perfil de cámara escrito por «sv3dvision calibrate»: su distancia focal, punto principal, k1 y k2 con su covarianza, propagada</translation>
    </message>
    <message>
        <source>Use EXIF focal</source>
        <translation>Usar la focal EXIF</translation>
    </message>
    <message>
        <source>Intrinsics</source>
        <translation>Parámetros internos</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>Modo</translation>
    </message>
    <message>
        <source>Used</source>
        <translation>En uso</translation>
    </message>
    <message>
        <source>Focal length</source>
        <translation>Distancia focal</translation>
    </message>
    <message>
        <source>… in mm</source>
        <translation>… en mm</translation>
    </message>
    <message>
        <source>Sensor width</source>
        <translation>Anchura del sensor</translation>
    </message>
    <message>
        <source>Lock focal</source>
        <translation>Fijar la focal</translation>
    </message>
    <message>
        <source>Principal point</source>
        <translation>Punto principal</translation>
    </message>
    <message>
        <source>Lock point</source>
        <translation>Fijar el punto</translation>
    </message>
    <message>
        <source>σ k1, k2</source>
        <translation>σ k1, k2</translation>
    </message>
    <message>
        <source>Orientation (degrees)</source>
        <translation>Orientación (grados)</translation>
    </message>
    <message>
        <source>Horizon</source>
        <translation>Horizonte</translation>
    </message>
    <message>
        <source>Camera position (world frame, Z up)</source>
        <translation>Posición de la cámara (sistema de la escena, Z hacia arriba)</translation>
    </message>
    <message>
        <source>Solver messages</source>
        <translation>Mensajes del cálculo</translation>
    </message>
    <message>
        <source>Use the focal length of the photo&apos;s EXIF, {f} ± {s} px ({source}), as a prior with its σ</source>
        <translation>Usar la distancia focal del EXIF de la foto, {f} ± {s} px ({source}), como información previa con su σ</translation>
    </message>
    <message>
        <source>The photo&apos;s EXIF gives no focal length</source>
        <translation>El EXIF de la foto no da distancia focal</translation>
    </message>
    <message>
        <source>{mm} mm (sensor width)</source>
        <translation>{mm} mm (anchura del sensor)</translation>
    </message>
    <message>
        <source>{mm} mm (EXIF focal plane)</source>
        <translation>{mm} mm (plano focal del EXIF)</translation>
    </message>
    <message>
        <source>{unknown} (needs the sensor width)</source>
        <translation>{unknown} (necesita la anchura del sensor)</translation>
    </message>
    <message>
        <source>{s1} (estimated); k2 held at 0</source>
        <translation>{s1} (estimada); k2 fijado en 0</translation>
    </message>
    <message>
        <source>{s1}, {s2} (estimated)</source>
        <translation>{s1}; {s2} (estimadas)</translation>
    </message>
    <message>
        <source>k1 {k1} ± {s1}, k2 {k2} ± {s2} (measured on the photo)</source>
        <translation>k1 {k1} ± {s1}; k2 {k2} ± {s2} (medidos en la foto)</translation>
    </message>
    <message>
        <source>— (entered: exact)</source>
        <translation>— (introducidos: exactos)</translation>
    </message>
    <message>
        <source>— (no distortion)</source>
        <translation>— (sin distorsión)</translation>
    </message>
    <message>
        <source>σ of k1, k2 when they were estimated from the lines (propagated into every result); values typed in are taken as exact</source>
        <translation>σ de k1, k2 cuando se estimaron a partir de las líneas (se propaga a cada resultado); los valores escritos se toman como exactos</translation>
    </message>
    <message>
        <source>In use: the camera profile {path} (SHA-256 {sha})</source>
        <translation>En uso: el perfil de cámara {path} (SHA-256 {sha})</translation>
    </message>
    <message>
        <source>{cx}, {cy} px</source>
        <translation>{cx}; {cy} px</translation>
    </message>
    <message>
        <source>Unknown until a reference distance (or two known points) gives the scale.</source>
        <translation>Desconocida hasta que una distancia de referencia (o dos puntos conocidos) dé la escala.</translation>
    </message>
    <message>
        <source>✓ The camera is calibrated; no warnings.</source>
        <translation>✓ La cámara está calibrada; no hay avisos.</translation>
    </message>
    <message>
        <source>{icon} {message}</source>
        <translation>{icon} {message}</translation>
    </message>
    <message>
        <source>Use a camera profile</source>
        <translation>Usar un perfil de cámara</translation>
    </message>
    <message>
        <source>Cannot use the camera profile: {error}</source>
        <translation>No se puede usar el perfil de cámara: {error}</translation>
    </message>
</context>
<context>
    <name>Canvas</name>
    <message>
        <source>VP {axis} off image ({u}, {v})</source>
        <translation>PF {axis} fuera de la imagen ({u}; {v})</translation>
    </message>
    <message>
        <source>VP {axis} at infinity</source>
        <translation>PF {axis} en el infinito</translation>
    </message>
    <message>
        <source>VP {axis}</source>
        <translation>PF {axis}</translation>
    </message>
    <message>
        <source>horizon</source>
        <translation>horizonte</translation>
    </message>
</context>
<context>
    <name>ConstraintEditor</name>
    <message>
        <source>no point selected</source>
        <translation>ningún punto seleccionado</translation>
    </message>
    <message>
        <source>The point&apos;s name, shown on the photo, in 3-D, in the tables and the report; type a new one and press Enter</source>
        <translation>El nombre del punto, que se muestra en la foto, en 3D, en las tablas y en el informe; escriba uno nuevo y pulse Intro</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>Aplicar</translation>
    </message>
    <message>
        <source>Delete point…</source>
        <translation>Eliminar punto…</translation>
    </message>
    <message>
        <source>Delete this point (Delete key on the photo); what uses it is named first</source>
        <translation>Eliminar este punto (tecla Supr sobre la foto); antes se indica qué lo usa</translation>
    </message>
    <message>
        <source>name</source>
        <translation>nombre</translation>
    </message>
    <message>
        <source>lies on</source>
        <translation>está en</translation>
    </message>
    <message>
        <source>through</source>
        <translation>por</translation>
    </message>
    <message>
        <source>and</source>
        <translation>y</translation>
    </message>
    <message>
        <source>point {name} ({letter}): on {where}</source>
        <translation>punto {name} ({letter}): en {where}</translation>
    </message>
    <message>
        <source>refused</source>
        <translation>rechazado</translation>
    </message>
</context>
<context>
    <name>Dates</name>
    <message>
        <source>January</source>
        <translation>enero</translation>
    </message>
    <message>
        <source>February</source>
        <translation>febrero</translation>
    </message>
    <message>
        <source>March</source>
        <translation>marzo</translation>
    </message>
    <message>
        <source>April</source>
        <translation>abril</translation>
    </message>
    <message>
        <source>May</source>
        <translation>mayo</translation>
    </message>
    <message>
        <source>June</source>
        <translation>junio</translation>
    </message>
    <message>
        <source>July</source>
        <translation>julio</translation>
    </message>
    <message>
        <source>August</source>
        <translation>agosto</translation>
    </message>
    <message>
        <source>September</source>
        <translation>septiembre</translation>
    </message>
    <message>
        <source>October</source>
        <translation>octubre</translation>
    </message>
    <message>
        <source>November</source>
        <translation>noviembre</translation>
    </message>
    <message>
        <source>December</source>
        <translation>diciembre</translation>
    </message>
    <message>
        <source>{year:04d}-{month:02d}-{day:02d}</source>
        <comment>a calendar date; {month_name} is the month in words (e.g. 18 de {month_name} de {year})</comment>
        <translation>{day} de {month_name} de {year}</translation>
    </message>
</context>
<context>
    <name>EvidencePanel</name>
    <message>
        <source>File</source>
        <translation>Archivo</translation>
    </message>
    <message>
        <source>Folder</source>
        <translation>Carpeta</translation>
    </message>
    <message>
        <source>File size</source>
        <translation>Tamaño del archivo</translation>
    </message>
    <message>
        <source>Image</source>
        <translation>Imagen</translation>
    </message>
    <message>
        <source>Camera (EXIF)</source>
        <translation>Cámara (EXIF)</translation>
    </message>
    <message>
        <source>Lens</source>
        <translation>Objetivo</translation>
    </message>
    <message>
        <source>Focal (EXIF)</source>
        <translation>Focal (EXIF)</translation>
    </message>
    <message>
        <source>SHA-256</source>
        <translation>SHA-256</translation>
    </message>
    <message>
        <source>Project</source>
        <translation>Proyecto</translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation>Avisos</translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation>no registrado</translation>
    </message>
    <message>
        <source>{width} × {height} px</source>
        <translation>{width} × {height} px</translation>
    </message>
    <message>
        <source>{size}, EXIF orientation {n}</source>
        <translation>{size}, orientación EXIF {n}</translation>
    </message>
    <message>
        <source>{mm} mm (35 mm equiv.)</source>
        <translation>{mm} mm (equiv. 35 mm)</translation>
    </message>
    <message>
        <source>not saved yet</source>
        <translation>todavía sin guardar</translation>
    </message>
    <message>
        <source>none</source>
        <translation>ninguno</translation>
    </message>
</context>
<context>
    <name>Exports</name>
    <message>
        <source>VRML 2.0, wireframe (.wrl)…</source>
        <translation>VRML 2.0, alambre (.wrl)…</translation>
    </message>
    <message>
        <source>VRML 2.0, shaded (.wrl)…</source>
        <translation>VRML 2.0, sombreado (.wrl)…</translation>
    </message>
    <message>
        <source>VRML 2.0, textured (.wrl)…</source>
        <translation>VRML 2.0, texturizado (.wrl)…</translation>
    </message>
    <message>
        <source>glTF binary (.glb)…</source>
        <translation>glTF binario (.glb)…</translation>
    </message>
    <message>
        <source>glTF (.gltf)…</source>
        <translation>glTF (.gltf)…</translation>
    </message>
    <message>
        <source>OBJ + MTL (.obj)…</source>
        <translation>OBJ + MTL (.obj)…</translation>
    </message>
    <message>
        <source>PLY (.ply)…</source>
        <translation>PLY (.ply)…</translation>
    </message>
    <message>
        <source>Measurements as CSV (.csv)…</source>
        <translation>Mediciones en CSV (.csv)…</translation>
    </message>
    <message>
        <source>Measurements as CSV, local number format (.csv)…</source>
        <translation>Mediciones en CSV, formato numérico local (coma decimal, «;») (.csv)…</translation>
    </message>
    <message>
        <source>Whole solution as JSON (.json)…</source>
        <translation>Solución completa en JSON (.json)…</translation>
    </message>
    <message numerus="yes">
        <source>… and %n more</source>
        <translation>
            <numerusform>… y %n más</numerusform>
            <numerusform>… y %n más</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Replace %n existing file(s)?</source>
        <translation>
            <numerusform>¿Sustituir %n archivo existente?</numerusform>
            <numerusform>¿Sustituir %n archivos existentes?</numerusform>
        </translation>
    </message>
    <message>
        <source>Replace the existing file {name}?</source>
        <translation>¿Sustituir el archivo existente {name}?</translation>
    </message>
    <message>
        <source>Replace</source>
        <translation>Sustituir</translation>
    </message>
</context>
<context>
    <name>FacesPanel</name>
    <message>
        <source>Planar faces recorded in the project and proposed from the points and the area measurements; tick or untick one to choose what is exported and shown in 3-D (recorded in the project, undoable)</source>
        <translation>Caras planas registradas en el proyecto y propuestas a partir de los puntos y de las mediciones de área; marque o desmarque una para elegir qué se exporta y se muestra en 3D (se registra en el proyecto y se puede deshacer)</translation>
    </message>
    <message>
        <source>Faces: the ticked ones are exported and shown in 3-D</source>
        <translation>Caras: las marcadas se exportan y se muestran en 3D</translation>
    </message>
    <message>
        <source>no solution yet</source>
        <translation>todavía no hay solución</translation>
    </message>
    <message numerus="yes">
        <source>{kind}, %n corners, recorded</source>
        <translation>
            <numerusform>{kind}, %n vértice, registrada</numerusform>
            <numerusform>{kind}, %n vértices, registrada</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>{kind}, %n corners, proposed</source>
        <translation>
            <numerusform>{kind}, %n vértice, propuesta</numerusform>
            <numerusform>{kind}, %n vértices, propuesta</numerusform>
        </translation>
    </message>
    <message>
        <source>{face}: {details}
bounded by the photo&apos;s extent and the solved points; recorded by its id, its outline follows the solution</source>
        <translation>{face}: {details}
limitada por la extensión de la foto y los puntos resueltos; registrada por su id, su contorno sigue a la solución</translation>
    </message>
    <message>
        <source>{face}: {details}
corners: {corners}</source>
        <translation>{face}: {details}
vértices: {corners}</translation>
    </message>
    <message>
        <source>no face can be proposed</source>
        <translation>no se puede proponer ninguna cara</translation>
    </message>
    <message>
        <source>floor</source>
        <translation>suelo</translation>
    </message>
    <message>
        <source>horizontal</source>
        <translation>horizontal</translation>
    </message>
    <message>
        <source>wall_X</source>
        <translation>pared X</translation>
    </message>
    <message>
        <source>wall_Y</source>
        <translation>pared Y</translation>
    </message>
    <message>
        <source>vertical</source>
        <translation>vertical</translation>
    </message>
    <message>
        <source>plane</source>
        <translation>plano</translation>
    </message>
    <message>
        <source>Rename…</source>
        <translation>Cambiar nombre…</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Eliminar</translation>
    </message>
    <message>
        <source>Name of face {name}:</source>
        <translation>Nombre de la cara {name}:</translation>
    </message>
    <message>
        <source>There is already a face &quot;{name}&quot;.</source>
        <translation>Ya existe una cara «{name}».</translation>
    </message>
    <message>
        <source>face {name} deleted (Undo brings it back)</source>
        <translation>cara {name} eliminada (Deshacer la recupera)</translation>
    </message>
</context>
<context>
    <name>GeometryPanel</name>
    <message>
        <source>All steps</source>
        <translation>Todos los pasos</translation>
    </message>
    <message>
        <source>1. Lines of a direction meet at its vanishing point</source>
        <translation>1. Las líneas de una dirección se cortan en su punto de fuga</translation>
    </message>
    <message>
        <source>2. The vanishing points form a triangle</source>
        <translation>2. Los puntos de fuga forman un triángulo</translation>
    </message>
    <message>
        <source>3. Its altitudes meet at the principal point</source>
        <translation>3. Sus alturas se cortan en el punto principal</translation>
    </message>
    <message>
        <source>4. The horizon joins the horizontal vanishing points</source>
        <translation>4. La línea de horizonte une los puntos de fuga horizontales</translation>
    </message>
    <message>
        <source>5. The focal length is the radius of the sphere of view</source>
        <translation>5. La distancia focal es el radio de la esfera de visión</translation>
    </message>
    <message>
        <source>f = {f} px (solved)</source>
        <translation>f = {f} px (calculada)</translation>
    </message>
    <message>
        <source>no camera yet: f assumed {factor} × image side</source>
        <translation>todavía no hay cámara: f supuesta {factor} × lado de la imagen</translation>
    </message>
    <message>
        <source>Gaussian sphere: line normals; ■ directions</source>
        <translation>Esfera de Gauss: normales de las líneas; ■ direcciones</translation>
    </message>
    <message>
        <source>Show the geometry on the photo</source>
        <translation>Mostrar la geometría sobre la foto</translation>
    </message>
    <message>
        <source>No camera yet: at least two directions with two lines each are needed.</source>
        <translation>Todavía no hay cámara: se necesitan al menos dos direcciones con dos líneas cada una.</translation>
    </message>
    <message>
        <source>the orthocentre of the VP triangle</source>
        <translation>el ortocentro del triángulo de puntos de fuga</translation>
    </message>
    <message>
        <source>assumed (2-VP mode)</source>
        <translation>supuesto (modo de 2 puntos de fuga)</translation>
    </message>
    <message>
        <source>known (locked)</source>
        <translation>conocido (fijado)</translation>
    </message>
    <message>
        <source>Principal point ({cx}, {cy}) px is {how}; focal length f = {f} px, the radius of the sphere of view.</source>
        <translation>El punto principal ({cx}; {cy}) px es {how}; distancia focal f = {f} px, el radio de la esfera de visión.</translation>
    </message>
</context>
<context>
    <name>Help</name>
    <message>
        <source> or </source>
        <translation> o </translation>
    </message>
    <message>
        <source>Keyboard shortcuts</source>
        <translation>Atajos de teclado</translation>
    </message>
    <message>
        <source>Command</source>
        <translation>Orden</translation>
    </message>
    <message>
        <source>Keys</source>
        <translation>Teclas</translation>
    </message>
    <message>
        <source>Menu or toolbar</source>
        <translation>Menú o barra de herramientas</translation>
    </message>
    <message>
        <source>sv3dvision manual</source>
        <translation>Manual de sv3dvision</translation>
    </message>
    <message>
        <source>not stated</source>
        <translation>no consta</translation>
    </message>
    <message>
        <source>&lt;h3&gt;sv3dvision {version}&lt;/h3&gt;&lt;p&gt;Metric analysis of a scene from a single photograph (forensic single-image photogrammetry), each number with its standard deviation.&lt;/p&gt;&lt;p&gt;Licence: {licence}. The libraries below are used under their own licences; Qt is used through PySide6 under the LGPL (version 3): it may be replaced by a compatible build.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;sv3dvision {version}&lt;/h3&gt;&lt;p&gt;Medición métrica de una escena a partir de una sola fotografía (fotogrametría forense de imagen única), cada número con su desviación típica.&lt;/p&gt;&lt;p&gt;Licencia: {licence}. Las bibliotecas siguientes se usan bajo sus propias licencias; Qt se usa a través de PySide6 bajo la LGPL (versión 3): puede sustituirse por una compilación compatible.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>About sv3dvision</source>
        <translation>Acerca de sv3dvision</translation>
    </message>
    <message>
        <source>Library</source>
        <translation>Biblioteca</translation>
    </message>
    <message>
        <source>Version</source>
        <translation>Versión</translation>
    </message>
    <message>
        <source>Licence</source>
        <translation>Licencia</translation>
    </message>
</context>
<context>
    <name>Language</name>
    <message>
        <source>System language</source>
        <translation>Idioma del sistema</translation>
    </message>
    <message>
        <source>sv3dvision: no {lang} translation found; using English</source>
        <translation>sv3dvision: no se encuentra la traducción «{lang}»; se usa el inglés</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Idioma</translation>
    </message>
    <message>
        <source>The language changes the next time sv3dvision starts.</source>
        <translation>El idioma cambia la próxima vez que se inicie sv3dvision.</translation>
    </message>
</context>
<context>
    <name>LineInspector</name>
    <message>
        <source>Line</source>
        <translation>Línea</translation>
    </message>
    <message>
        <source>Length px</source>
        <translation>Longitud px</translation>
    </message>
    <message>
        <source>Residual px</source>
        <translation>Residuo px</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Estado</translation>
    </message>
    <message>
        <source>Outliers (not in the solve)</source>
        <translation>Atípicas (fuera del cálculo)</translation>
    </message>
    <message>
        <source>Direction {axis}</source>
        <translation>Dirección {axis}</translation>
    </message>
    <message numerus="yes">
        <source>{name} — %n line(s)</source>
        <translation>
            <numerusform>{name} — %n línea</numerusform>
            <numerusform>{name} — %n líneas</numerusform>
        </translation>
    </message>
    <message>
        <source>{text}, RMS {rms} px</source>
        <translation>{text}, RMS {rms} px</translation>
    </message>
    <message numerus="yes">
        <source>{text}, %n rejected by the fit</source>
        <translation>
            <numerusform>{text}, %n rechazada por el ajuste</numerusform>
            <numerusform>{text}, %n rechazadas por el ajuste</numerusform>
        </translation>
    </message>
    <message>
        <source>{text}, all used</source>
        <translation>{text}, todas usadas</translation>
    </message>
    <message>
        <source>outlier</source>
        <translation>atípica</translation>
    </message>
    <message>
        <source>rejected</source>
        <translation>rechazada</translation>
    </message>
    <message>
        <source>used</source>
        <translation>usada</translation>
    </message>
    <message>
        <source>{line}: {d} px from the vanishing point of {axis}; rejected by the robust fit (not used)</source>
        <translation>{line}: a {d} px del punto de fuga de {axis}; rechazada por el ajuste robusto (no se usa)</translation>
    </message>
    <message>
        <source>{line}: {d} px from the vanishing point of {axis}; used in the fit</source>
        <translation>{line}: a {d} px del punto de fuga de {axis}; usada en el ajuste</translation>
    </message>
    <message>
        <source>Draw line</source>
        <translation>Trazar línea</translation>
    </message>
    <message>
        <source>Drag on the photo to draw a new line of the chosen direction (L)</source>
        <translation>Arrastre sobre la foto para trazar una línea nueva de la dirección elegida (L)</translation>
    </message>
    <message>
        <source>direction</source>
        <translation>dirección</translation>
    </message>
    <message>
        <source>Selection:</source>
        <translation>Selección:</translation>
    </message>
    <message>
        <source>Assign the selected lines to direction {axis}</source>
        <translation>Asignar las líneas seleccionadas a la dirección {axis}</translation>
    </message>
    <message>
        <source>Outlier</source>
        <translation>Atípica</translation>
    </message>
    <message>
        <source>Leave the selected lines out of the solve (kept, grey)</source>
        <translation>Dejar las líneas seleccionadas fuera del cálculo (se conservan, en gris)</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Eliminar</translation>
    </message>
    <message>
        <source>Delete the selected lines (Del)</source>
        <translation>Eliminar las líneas seleccionadas (Supr)</translation>
    </message>
</context>
<context>
    <name>Loupe</name>
    <message>
        <source>{x}, {y} px  ×{zoom}</source>
        <translation>{x}; {y} px  ×{zoom}</translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <source>References</source>
        <translation>Referencias</translation>
    </message>
    <message>
        <source>Open a photo or a project to enter its scale references.</source>
        <translation>Abra una foto o un proyecto para introducir sus referencias de escala.</translation>
    </message>
    <message>
        <source>Length &amp;unit</source>
        <translation>&amp;Unidad de longitud</translation>
    </message>
    <message>
        <source>Show lengths in {unit} (the project stays in metres)</source>
        <translation>Mostrar las longitudes en {unit} (el proyecto sigue en metros)</translation>
    </message>
    <message>
        <source>View</source>
        <translation>Ver</translation>
    </message>
    <message>
        <source>Check the reference {a} – {b}: {why}</source>
        <translation>Compruebe la referencia {a} – {b}: {why}</translation>
    </message>
    <message>
        <source>X lines</source>
        <translation>líneas X</translation>
    </message>
    <message>
        <source>Y lines</source>
        <translation>líneas Y</translation>
    </message>
    <message>
        <source>Z lines (vertical)</source>
        <translation>Líneas Z (verticales)</translation>
    </message>
    <message>
        <source>Outliers and rejected lines</source>
        <translation>Líneas atípicas y rechazadas</translation>
    </message>
    <message>
        <source>{family} lines</source>
        <translation>Líneas {family}</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>&amp;Abrir…</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Guardar</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>Guardar &amp;como…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Salir</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Deshacer</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Rehacer</translation>
    </message>
    <message>
        <source>Zoom &amp;in</source>
        <translation>&amp;Acercar</translation>
    </message>
    <message>
        <source>Zoom &amp;out</source>
        <translation>Ale&amp;jar</translation>
    </message>
    <message>
        <source>&amp;Fit to window</source>
        <translation>A&amp;justar a la ventana</translation>
    </message>
    <message>
        <source>&amp;Actual pixels (1:1)</source>
        <translation>&amp;Píxeles reales (1:1)</translation>
    </message>
    <message>
        <source>&amp;Loupe</source>
        <translation>&amp;Lupa</translation>
    </message>
    <message>
        <source>A magnifier for sub-pixel placement</source>
        <translation>Una lupa para colocar con precisión de subpíxel</translation>
    </message>
    <message>
        <source>&amp;Draw line</source>
        <translation>&amp;Trazar línea</translation>
    </message>
    <message>
        <source>Drag on the photo to draw a new line of the chosen direction</source>
        <translation>Arrastre sobre la foto para trazar una línea nueva de la dirección elegida</translation>
    </message>
    <message>
        <source>&amp;Auto-extract lines</source>
        <translation>E&amp;xtraer líneas (auto)</translation>
    </message>
    <message>
        <source>Extract lines automatically when a &amp;photo is opened</source>
        <translation>Extraer líneas automáticamente al abrir una &amp;foto</translation>
    </message>
    <message>
        <source>A setting, kept between sessions</source>
        <translation>Un ajuste que se conserva entre sesiones</translation>
    </message>
    <message>
        <source>Fill the missing directions when a project with lines is opened</source>
        <translation>Completar las direcciones que faltan al abrir un proyecto con líneas</translation>
    </message>
    <message>
        <source>A setting, kept between sessions: the lines drawn are never replaced</source>
        <translation>Un ajuste que se conserva entre sesiones: las líneas trazadas nunca se sustituyen</translation>
    </message>
    <message>
        <source>Show the &amp;geometry</source>
        <translation>Mostrar la &amp;geometría</translation>
    </message>
    <message>
        <source>Points and &amp;measurements</source>
        <translation>Puntos y &amp;mediciones</translation>
    </message>
    <message>
        <source>&amp;Vanishing points</source>
        <translation>Puntos de &amp;fuga</translation>
    </message>
    <message>
        <source>&amp;Horizon</source>
        <translation>Línea de &amp;horizonte</translation>
    </message>
    <message>
        <source>&amp;Report (PDF)…</source>
        <translation>&amp;Informe (PDF)…</translation>
    </message>
    <message>
        <source>The court report: camera, references, measurements with σ</source>
        <translation>El informe pericial: cámara, referencias, mediciones con σ</translation>
    </message>
    <message>
        <source>&amp;Keyboard shortcuts</source>
        <translation>&amp;Atajos de teclado</translation>
    </message>
    <message>
        <source>&amp;Manual</source>
        <translation>&amp;Manual</translation>
    </message>
    <message>
        <source>Open the &amp;sample</source>
        <translation>Abrir el &amp;ejemplo</translation>
    </message>
    <message>
        <source>&amp;About sv3dvision</source>
        <translation>A&amp;cerca de sv3dvision</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Archivo</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>Abrir &amp;recientes</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>&amp;Exportar</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Editar</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ver</translation>
    </message>
    <message>
        <source>&amp;Lines shown</source>
        <translation>&amp;Líneas visibles</translation>
    </message>
    <message>
        <source>&amp;Lines</source>
        <translation>&amp;Líneas</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>A&amp;yuda</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>Principal</translation>
    </message>
    <message>
        <source>zoom {percent} %</source>
        <translation>zoom {percent} %</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(ninguno)</translation>
    </message>
    <message>
        <source>u {u}  v {v} px</source>
        <translation>u {u}  v {v} px</translation>
    </message>
    <message>
        <source>floor X {x}  Y {y} m</source>
        <translation>suelo X {x}  Y {y} m</translation>
    </message>
    <message>
        <source>The sample is a copy in {folder}: save it elsewhere to keep it.</source>
        <translation>El ejemplo es una copia en {folder}: guárdelo en otro lugar para conservarlo.</translation>
    </message>
    <message>
        <source>Photos (*.jpg *.jpeg *.png *.tif *.tiff *.bmp *.webp)</source>
        <translation>Fotos (*.jpg *.jpeg *.png *.tif *.tiff *.bmp *.webp)</translation>
    </message>
    <message>
        <source>Projects (*.json)</source>
        <translation>Proyectos (*.json)</translation>
    </message>
    <message>
        <source>All files (*)</source>
        <translation>Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Open a photo or a project</source>
        <translation>Abrir una foto o un proyecto</translation>
    </message>
    <message>
        <source>Cannot open {name}: {reason}</source>
        <translation>No se puede abrir {name}: {reason}</translation>
    </message>
    <message>
        <source>{name} holds {n} photos of one scene; this version of the window opens one-photo projects only: measure it with &apos;sv3dvision measure {name}&apos;</source>
        <translation>{name} contiene {n} fotos de una misma escena; esta versión de la ventana solo abre proyectos de una foto: mídalo con «sv3dvision measure {name}»</translation>
    </message>
    <message>
        <source>The photo of this project cannot be shown (see the warning above).</source>
        <translation>La foto de este proyecto no se puede mostrar (véase el aviso superior).</translation>
    </message>
    <message>
        <source>⚠ {message}</source>
        <translation>⚠ {message}</translation>
    </message>
    <message>
        <source>Save the project</source>
        <translation>Guardar el proyecto</translation>
    </message>
    <message>
        <source>Refusing to write the project over the photo.</source>
        <translation>No se escribe el proyecto encima de la foto.</translation>
    </message>
    <message>
        <source>Cannot save {path}: {reason}</source>
        <translation>No se puede guardar {path}: {reason}</translation>
    </message>
    <message>
        <source>Saved {path}</source>
        <translation>Guardado {path}</translation>
    </message>
    <message>
        <source>Use {n} outlier line(s) as {axis}</source>
        <translation>Usar {n} línea(s) atípica(s) como {axis}</translation>
    </message>
    <message>
        <source>Mark {n} lines as outliers</source>
        <translation>Marcar {n} líneas como atípicas</translation>
    </message>
    <message>
        <source>Mark 1 line as outlier</source>
        <translation>Marcar 1 línea como atípica</translation>
    </message>
    <message>
        <source>Delete {n} lines</source>
        <translation>Eliminar {n} líneas</translation>
    </message>
    <message>
        <source>An export is still being written; wait for it.</source>
        <translation>Todavía se está escribiendo una exportación; espere a que termine.</translation>
    </message>
    <message>
        <source>Export ({format})</source>
        <translation>Exportar ({format})</translation>
    </message>
    <message>
        <source>Cannot export: {reason}</source>
        <translation>No se puede exportar: {reason}</translation>
    </message>
    <message>
        <source>Exporting {name}…</source>
        <translation>Exportando {name}…</translation>
    </message>
    <message>
        <source>Export of {name} cancelled: nothing written</source>
        <translation>Exportación de {name} cancelada: no se ha escrito nada</translation>
    </message>
    <message>
        <source>Cannot export {name}: {reason}</source>
        <translation>No se puede exportar {name}: {reason}</translation>
    </message>
    <message>
        <source>Exported {n} file(s): {path} ({count} warning(s): {first})</source>
        <translation>Exportados {n} archivo(s): {path} ({count} aviso(s): {first})</translation>
    </message>
    <message>
        <source>Exported {n} file(s): {path}</source>
        <translation>Exportados {n} archivo(s): {path}</translation>
    </message>
    <message>
        <source>Write the report</source>
        <translation>Escribir el informe</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <source>there is no solution yet (wait for the solve to finish)</source>
        <translation>todavía no hay solución (espere a que termine el cálculo)</translation>
    </message>
    <message>
        <source>Cannot write the report: {reason}</source>
        <translation>No se puede escribir el informe: {reason}</translation>
    </message>
    <message>
        <source>Writing the report {name}…</source>
        <translation>Escribiendo el informe {name}…</translation>
    </message>
    <message>
        <source>the project has not been saved: save it and write the report again so that the numbers can be reproduced from its file</source>
        <translation>el proyecto no se ha guardado: guárdelo y vuelva a generar el informe para que los resultados puedan reproducirse a partir de su archivo</translation>
    </message>
    <message>
        <source>the project has changes not saved in {name}: save it and write the report again so that the SHA-256 names the file the numbers come from</source>
        <translation>el proyecto tiene cambios no guardados en {name}: guárdelo y vuelva a generar el informe para que el SHA-256 identifique el archivo del que proceden los resultados</translation>
    </message>
    <message>
        <source>Cannot write the report {name}: {reason}</source>
        <translation>No se puede escribir el informe {name}: {reason}</translation>
    </message>
    <message>
        <source>Report written: {path}</source>
        <translation>Informe escrito: {path}</translation>
    </message>
    <message>
        <source>Vanishing lines</source>
        <translation>Líneas de fuga</translation>
    </message>
    <message>
        <source>Auto-extract</source>
        <translation>Extracción automática</translation>
    </message>
    <message>
        <source>Geometry</source>
        <translation>Geometría</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Cámara</translation>
    </message>
    <message>
        <source>Evidence</source>
        <translation>Evidencia</translation>
    </message>
    <message>
        <source>Open a photo or a project (Ctrl+O), or drop a file here.</source>
        <translation>Abra una foto o un proyecto (Ctrl+O), o suelte un archivo aquí.</translation>
    </message>
    <message>
        <source>Undo: {label}</source>
        <translation>Deshacer: {label}</translation>
    </message>
    <message>
        <source>Redo: {label}</source>
        <translation>Rehacer: {label}</translation>
    </message>
    <message>
        <source>Undo {label} (Ctrl+Z)</source>
        <translation>Deshacer {label} (Ctrl+Z)</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Deshacer</translation>
    </message>
    <message>
        <source>Redo {label} (Ctrl+Shift+Z)</source>
        <translation>Rehacer {label} (Ctrl+Mayús+Z)</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Rehacer</translation>
    </message>
    <message>
        <source>solving…</source>
        <translation>calculando…</translation>
    </message>
    <message>
        <source>solved in {ms} ms</source>
        <translation>calculado en {ms} ms</translation>
    </message>
    <message>
        <source>Not done: {reason}</source>
        <translation>No se ha hecho: {reason}</translation>
    </message>
    <message>
        <source>Cannot record the faces: {reason}</source>
        <translation>No se pueden registrar las caras: {reason}</translation>
    </message>
    <message>
        <source>Measurements</source>
        <translation>Mediciones</translation>
    </message>
    <message>
        <source>Open a photo or a project to measure.</source>
        <translation>Abra una foto o un proyecto para medir.</translation>
    </message>
    <message>
        <source>3-D view</source>
        <translation>Vista 3D</translation>
    </message>
    <message>
        <source>Point constraint</source>
        <translation>Restricción del punto</translation>
    </message>
    <message>
        <source>Open a photo or a project.</source>
        <translation>Abra una foto o un proyecto.</translation>
    </message>
    <message>
        <source>The 3-D view appears with the first solved document.</source>
        <translation>La vista 3D aparece con el primer documento resuelto.</translation>
    </message>
    <message>
        <source>The 3-D view needs a display: it cannot render on Qt&apos;s offscreen platform.</source>
        <translation>La vista 3D necesita una pantalla: no puede dibujarse en la plataforma offscreen de Qt.</translation>
    </message>
</context>
<context>
    <name>MeasureTools</name>
    <message>
        <source>face {face}: not all its points are solved yet; its plane is checked at export</source>
        <translation>cara {face}: todavía no están resueltos todos sus puntos; su plano se comprueba al exportar</translation>
    </message>
    <message>
        <source>face {face}: its points are on one line, not a face; the export will skip it</source>
        <translation>cara {face}: sus puntos están sobre una recta, no forman una cara; la exportación la omitirá</translation>
    </message>
    <message>
        <source>face {face}: its points are not on one plane (one is {mm} mm off the best plane); the export will warn and skip it</source>
        <translation>cara {face}: sus puntos no están en un mismo plano (uno dista {mm} mm del plano de mejor ajuste); la exportación avisará y la omitirá</translation>
    </message>
    <message>
        <source>{tool} ({key}): {what}</source>
        <translation>{tool} ({key}): {what}</translation>
    </message>
    <message>
        <source>{name} placed on {where}; rename it in the Point panel or with F2</source>
        <translation>{name} colocado en {where}; cámbiele el nombre en el panel Punto o con F2</translation>
    </message>
    <message>
        <source>click an existing point first</source>
        <translation>haga clic antes en un punto existente</translation>
    </message>
    <message>
        <source>{name} is already part of this {tool}</source>
        <translation>{name} ya forma parte de esta {tool}</translation>
    </message>
    <message>
        <source>a face&apos;s corners are points of the project: click one (place a point first with a point tool)</source>
        <translation>los vértices de una cara son puntos del proyecto: haga clic en uno (coloque antes un punto con una herramienta de puntos)</translation>
    </message>
    <message>
        <source>Height: click the top: it snaps above the foot</source>
        <translation>Altura: haga clic en la parte superior: se ajusta sobre el pie</translation>
    </message>
    <message>
        <source>{tool}: a click uses the point {name}</source>
        <translation>{tool}: un clic usa el punto {name}</translation>
    </message>
    <message>
        <source>no face recorded</source>
        <translation>no se ha registrado ninguna cara</translation>
    </message>
    <message>
        <source>there is already a face &quot;{name}&quot;: choose another name</source>
        <translation>ya existe una cara «{name}»: elija otro nombre</translation>
    </message>
    <message numerus="yes">
        <source>face {name} recorded (%n corners)</source>
        <translation>
            <numerusform>cara {name} registrada (%n vértice)</numerusform>
            <numerusform>cara {name} registrada (%n vértices)</numerusform>
        </translation>
    </message>
    <message>
        <source>Measure</source>
        <translation>Medir</translation>
    </message>
    <message>
        <source>Measurements</source>
        <translation>Mediciones</translation>
    </message>
    <message>
        <source>point σ</source>
        <translation>σ del punto</translation>
    </message>
    <message>
        <source>σ of a clicked point, pixels (each coordinate); use the loupe to place to sub-pixel and lower it</source>
        <translation>σ de un punto marcado, en píxeles (cada coordenada); use la lupa para colocarlo con precisión de subpíxel y redúzcala</translation>
    </message>
    <message>
        <source>Select / drag</source>
        <translation>Seleccionar / arrastrar</translation>
    </message>
    <message>
        <source>Floor point</source>
        <translation>Punto del suelo</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>Altura</translation>
    </message>
    <message>
        <source>On vertical line</source>
        <translation>En vertical</translation>
    </message>
    <message>
        <source>On wall</source>
        <translation>En pared</translation>
    </message>
    <message>
        <source>On horizontal plane</source>
        <translation>En plano horizontal</translation>
    </message>
    <message>
        <source>On X = const</source>
        <translation>En X = const</translation>
    </message>
    <message>
        <source>On Y = const</source>
        <translation>En Y = const</translation>
    </message>
    <message>
        <source>On Z = const</source>
        <translation>En Z = const</translation>
    </message>
    <message>
        <source>Distance</source>
        <translation>Distancia</translation>
    </message>
    <message>
        <source>Area</source>
        <translation>Área</translation>
    </message>
    <message>
        <source>Angle</source>
        <translation>Ángulo</translation>
    </message>
    <message>
        <source>Reference distance</source>
        <translation>Referencia</translation>
    </message>
    <message>
        <source>Face</source>
        <translation>Cara</translation>
    </message>
    <message>
        <source>{tool}: there is no point here, and nothing is chosen for a new one: choose under “New points on” what it lies on (the floor, a plane, a line), or click an existing point</source>
        <translation>{tool}: aquí no hay ningún punto y no se ha elegido dónde va uno nuevo: elija en «Puntos nuevos en» dónde está (el suelo, un plano, una recta) o haga clic en un punto existente</translation>
    </message>
    <message>
        <source>{tool}: choose the point that {where} goes through (“New points on”), then click</source>
        <translation>{tool}: elija el punto por el que pasa {where} («Puntos nuevos en») y haga clic</translation>
    </message>
    <message>
        <source>{tool}: there is no point {name} for the new point to hang off</source>
        <translation>{tool}: no existe el punto {name} del que depende el punto nuevo</translation>
    </message>
    <message>
        <source>click a point to select it, drag it to move it</source>
        <translation>haga clic en un punto para seleccionarlo; arrástrelo para moverlo</translation>
    </message>
    <message>
        <source>click: a new point on the floor</source>
        <translation>clic: un punto nuevo en el suelo</translation>
    </message>
    <message>
        <source>click the top, then the foot (or an existing foot, then the top)</source>
        <translation>haga clic en la parte superior y luego en el pie (o en un pie existente y luego en la parte superior)</translation>
    </message>
    <message>
        <source>click a point, then a new point on the vertical line through it</source>
        <translation>haga clic en un punto y luego en un punto nuevo de la vertical que pasa por él</translation>
    </message>
    <message>
        <source>click two points, then a new point on the wall through them</source>
        <translation>haga clic en dos puntos y luego en un punto nuevo de la pared que pasa por ellos</translation>
    </message>
    <message>
        <source>click a point, then a new point on the horizontal plane through it</source>
        <translation>haga clic en un punto y luego en un punto nuevo del plano horizontal que pasa por él</translation>
    </message>
    <message>
        <source>click a point, then a new point on X = const</source>
        <translation>haga clic en un punto y luego en un punto nuevo con X = const</translation>
    </message>
    <message>
        <source>click a point, then a new point on Y = const</source>
        <translation>haga clic en un punto y luego en un punto nuevo con Y = const</translation>
    </message>
    <message>
        <source>click a point, then a new point on Z = const</source>
        <translation>haga clic en un punto y luego en un punto nuevo con Z = const</translation>
    </message>
    <message>
        <source>click two points</source>
        <translation>haga clic en dos puntos</translation>
    </message>
    <message>
        <source>click the corners, close on the first</source>
        <translation>haga clic en los vértices; cierre en el primero</translation>
    </message>
    <message>
        <source>click P, Q (the vertex), R</source>
        <translation>haga clic en P, Q (el vértice), R</translation>
    </message>
    <message>
        <source>click the two ends of a known length</source>
        <translation>haga clic en los dos extremos de una longitud conocida</translation>
    </message>
    <message>
        <source>click existing points in order, close on the first</source>
        <translation>haga clic en puntos existentes en orden; cierre en el primero</translation>
    </message>
    <message>
        <source>{tool}: choose what {which} lies on (“New points on”), then click it; or click an existing point</source>
        <translation>{tool}: elija dónde está {which} («Puntos nuevos en») y haga clic; o haga clic en un punto existente</translation>
    </message>
    <message>
        <source>{tool}: click {which}; a new point goes on {where} (an existing point is used as it is)</source>
        <translation>{tool}: haga clic en {which}; un punto nuevo va en {where} (un punto existente se usa tal cual)</translation>
    </message>
    <message>
        <source>{tool}: click the point(s) the new point hangs off ({n}/{k})</source>
        <translation>{tool}: haga clic en el punto o los puntos de los que depende el punto nuevo ({n}/{k})</translation>
    </message>
    <message>
        <source>{tool}: click the new point</source>
        <translation>{tool}: haga clic en el punto nuevo</translation>
    </message>
    <message>
        <source>Face: click the face&apos;s corners (existing points) in order; click the first again, press Enter or double-click to close</source>
        <translation>Cara: haga clic en los vértices de la cara (puntos existentes) en orden; para cerrar, vuelva a hacer clic en el primero, pulse Intro o haga doble clic</translation>
    </message>
    <message>
        <source>Select: click a point to select it (Delete removes it, right-click for more); drag it to move it</source>
        <translation>Seleccionar: haga clic en un punto para seleccionarlo (Supr lo elimina; clic derecho para más opciones); arrástrelo para moverlo</translation>
    </message>
    <message>
        <source>{tool}: {what}</source>
        <translation>{tool}: {what}</translation>
    </message>
    <message>
        <source>the top (e.g. the head), then the foot</source>
        <translation>la parte superior (p. ej. la cabeza) y luego el pie</translation>
    </message>
    <message>
        <source>the foot (it snaps straight below the top)</source>
        <translation>el pie (se ajusta justo debajo de la parte superior)</translation>
    </message>
    <message>
        <source>P, the end of the first arm</source>
        <translation>P, el extremo del primer lado</translation>
    </message>
    <message>
        <source>Q, the vertex</source>
        <translation>Q, el vértice</translation>
    </message>
    <message>
        <source>R, the end of the second arm</source>
        <translation>R, el extremo del segundo lado</translation>
    </message>
    <message>
        <source>the first corner</source>
        <translation>el primer vértice</translation>
    </message>
    <message>
        <source>corner {k} (the first again, Enter or a double-click closes it)</source>
        <translation>vértice {k} (el primero otra vez, Intro o un doble clic la cierran)</translation>
    </message>
    <message>
        <source>the first point</source>
        <translation>el primer punto</translation>
    </message>
    <message>
        <source>the second point</source>
        <translation>el segundo punto</translation>
    </message>
    <message>
        <source>the points built on it: {names}</source>
        <translation>los puntos construidos sobre él: {names}</translation>
    </message>
    <message>
        <source>the measurements {names}</source>
        <translation>las mediciones {names}</translation>
    </message>
    <message>
        <source>{a}–{b} ({length} m)</source>
        <translation>{a}–{b} ({length} m)</translation>
    </message>
    <message>
        <source>the references {names}</source>
        <translation>las referencias {names}</translation>
    </message>
    <message>
        <source>the faces {names}</source>
        <translation>las caras {names}</translation>
    </message>
    <message>
        <source>select a point to delete it</source>
        <translation>seleccione un punto para eliminarlo</translation>
    </message>
    <message>
        <source>Delete point {name}? This also deletes {others}.</source>
        <translation>¿Eliminar el punto {name}? También se eliminarán {others}.</translation>
    </message>
    <message>
        <source>nothing deleted</source>
        <translation>no se ha eliminado nada</translation>
    </message>
    <message>
        <source>point {name} deleted (Undo brings it back)</source>
        <translation>punto {name} eliminado (Deshacer lo recupera)</translation>
    </message>
    <message>
        <source>select a point to rename it</source>
        <translation>seleccione un punto para cambiarle el nombre</translation>
    </message>
    <message>
        <source>Name of point {name}:</source>
        <translation>Nombre del punto {name}:</translation>
    </message>
    <message>
        <source>there is already a point &quot;{name}&quot;</source>
        <translation>ya existe un punto «{name}»</translation>
    </message>
    <message>
        <source>Rename…</source>
        <translation>Cambiar nombre…</translation>
    </message>
    <message>
        <source>Change constraint…</source>
        <translation>Cambiar restricción…</translation>
    </message>
    <message>
        <source>Place new points on the plane through it</source>
        <translation>Colocar los puntos nuevos en el plano que pasa por él</translation>
    </message>
    <message>
        <source>Delete…</source>
        <translation>Eliminar…</translation>
    </message>
</context>
<context>
    <name>MeasurementTable</name>
    <message>
        <source>no value: same height</source>
        <translation>sin valor: misma altura</translation>
    </message>
    <message>
        <source>no value: collinear</source>
        <translation>sin valor: puntos alineados</translation>
    </message>
    <message>
        <source>no value: coincident points</source>
        <translation>sin valor: puntos coincidentes</translation>
    </message>
    <message>
        <source>mixed constraints</source>
        <translation>restricciones mixtas</translation>
    </message>
    <message>
        <source>select one measurement</source>
        <translation>seleccione una medición</translation>
    </message>
    <message>
        <source>{mid} added: type its name, or press Enter to keep it</source>
        <translation>{mid} añadida: escriba su nombre o pulse Intro para conservarlo</translation>
    </message>
    <message>
        <source>select the measurements to delete</source>
        <translation>seleccione las mediciones que desea eliminar</translation>
    </message>
    <message>
        <source>deleted {names} (Undo brings them back)</source>
        <translation>eliminadas {names} (Deshacer las recupera)</translation>
    </message>
    <message>
        <source>Rename…</source>
        <translation>Cambiar nombre…</translation>
    </message>
    <message>
        <source>Record take</source>
        <translation>Registrar toma</translation>
    </message>
    <message>
        <source>Measurement</source>
        <translation>Medición</translation>
    </message>
    <message>
        <source>Label (double-click to edit); the id when no label is set</source>
        <translation>Etiqueta (doble clic para editar); el id cuando no hay etiqueta</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Tipo</translation>
    </message>
    <message>
        <source>distance, height, area or angle</source>
        <translation>distancia, altura, área o ángulo</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>Puntos</translation>
    </message>
    <message>
        <source>The points measured, in order</source>
        <translation>Los puntos medidos, en orden</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Valor</translation>
    </message>
    <message>
        <source>Value from the solve (live while a point is dragged)</source>
        <translation>Valor del cálculo (en directo mientras se arrastra un punto)</translation>
    </message>
    <message>
        <source>σ</source>
        <translation>σ</translation>
    </message>
    <message>
        <source>Standard deviation by first-order propagation</source>
        <translation>Desviación típica por propagación de primer orden</translation>
    </message>
    <message>
        <source>95 % interval</source>
        <translation>IC 95 %</translation>
    </message>
    <message>
        <source>value ± 1.96 σ (σ to two significant digits)</source>
        <translation>valor ± 1,96 σ (σ con dos cifras significativas)</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Unidad</translation>
    </message>
    <message>
        <source>What the solve says about this measurement (hover for the whole warning)</source>
        <translation>Lo que dice el cálculo sobre esta medición (pase el ratón para ver el aviso completo)</translation>
    </message>
    <message>
        <source>Takes</source>
        <translation>Tomas</translation>
    </message>
    <message>
        <source>Number of repeated takes of this measurement</source>
        <translation>Número de tomas repetidas de esta medición</translation>
    </message>
    <message>
        <source>Mean</source>
        <translation>Media</translation>
    </message>
    <message>
        <source>Mean of the takes</source>
        <translation>Media de las tomas</translation>
    </message>
    <message>
        <source>S</source>
        <translation>S</translation>
    </message>
    <message>
        <source>Standard deviation of the takes (n − 1)</source>
        <translation>Desviación típica de las tomas (n − 1)</translation>
    </message>
    <message>
        <source>Student-t 95 %</source>
        <translation>t de Student 95 %</translation>
    </message>
    <message>
        <source>mean ± (1 + 1/n)^½ · S · t(n−1, 0.975), paper Eq. 12</source>
        <translation>media ± (1 + 1/n)^½ · S · t(n−1; 0,975), ec. 12 del artículo</translation>
    </message>
    <message>
        <source>Reference</source>
        <translation>Referencia</translation>
    </message>
    <message>
        <source>The true value, typed (double-click to edit)</source>
        <translation>El valor verdadero, escrito (doble clic para editar)</translation>
    </message>
    <message>
        <source>Discrepancy</source>
        <translation>Discrepancia</translation>
    </message>
    <message>
        <source>mean of the takes (or the value) − reference</source>
        <translation>media de las tomas (o el valor) − referencia</translation>
    </message>
    <message>
        <source>distance</source>
        <translation>distancia</translation>
    </message>
    <message>
        <source>height</source>
        <translation>altura</translation>
    </message>
    <message>
        <source>area</source>
        <translation>área</translation>
    </message>
    <message>
        <source>angle</source>
        <translation>ángulo</translation>
    </message>
    <message>
        <source>Copy CSV</source>
        <translation>Copiar CSV</translation>
    </message>
    <message>
        <source>Record the current positions of the selected measurement&apos;s points as one more take (e.g. another operator&apos;s)</source>
        <translation>Registrar las posiciones actuales de los puntos de la medición seleccionada como una toma más (p. ej. de otro operador)</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Eliminar</translation>
    </message>
    <message numerus="yes">
        <source>copied %n row(s)</source>
        <translation>
            <numerusform>copiada %n fila</numerusform>
            <numerusform>copiadas %n filas</numerusform>
        </translation>
    </message>
    <message>
        <source>select one measurement to record a take</source>
        <translation>seleccione una medición para registrar una toma</translation>
    </message>
    <message>
        <source>Operator (optional):</source>
        <translation>Operador (opcional):</translation>
    </message>
</context>
<context>
    <name>Placement</name>
    <message>
        <source>the floor (Z = 0)</source>
        <translation>el suelo (Z = 0)</translation>
    </message>
    <message>
        <source>the horizontal plane through {a}</source>
        <translation>el plano horizontal por {a}</translation>
    </message>
    <message>
        <source>the vertical line through {a}</source>
        <translation>la vertical por {a}</translation>
    </message>
    <message>
        <source>the wall through {a} and {b}</source>
        <translation>la pared por {a} y {b}</translation>
    </message>
    <message>
        <source>the plane X = const through {a}</source>
        <translation>el plano X = const por {a}</translation>
    </message>
    <message>
        <source>the plane Y = const through {a}</source>
        <translation>el plano Y = const por {a}</translation>
    </message>
    <message>
        <source>the plane Z = const through {a}</source>
        <translation>el plano Z = const por {a}</translation>
    </message>
    <message>
        <source>a known position (control point)</source>
        <translation>una posición conocida (punto de control)</translation>
    </message>
    <message>
        <source>nothing chosen</source>
        <translation>nada elegido</translation>
    </message>
    <message>
        <source>circle</source>
        <translation>círculo</translation>
    </message>
    <message>
        <source>square</source>
        <translation>cuadrado</translation>
    </message>
    <message>
        <source>triangle</source>
        <translation>triángulo</translation>
    </message>
    <message>
        <source>diamond</source>
        <translation>rombo</translation>
    </message>
    <message>
        <source>star</source>
        <translation>estrella</translation>
    </message>
    <message>
        <source>Where a new point goes when you click where there is no point. A click on an existing point uses it. Markers on the photo:</source>
        <translation>Dónde va un punto nuevo al hacer clic donde no hay ningún punto. Un clic en un punto existente lo usa. Marcadores en la foto:</translation>
    </message>
    <message>
        <source>{letter} {shape}: on {where}</source>
        <translation>{letter} {shape}: en {where}</translation>
    </message>
    <message>
        <source>New points on</source>
        <translation>Puntos nuevos en</translation>
    </message>
    <message>
        <source>— choose —</source>
        <translation>— elegir —</translation>
    </message>
    <message>
        <source>The point the plane or line goes through</source>
        <translation>El punto por el que pasa el plano o la recta</translation>
    </message>
    <message>
        <source>— point —</source>
        <translation>— punto —</translation>
    </message>
</context>
<context>
    <name>Problems</name>
    <message>
        <source>{file}: the image file cannot be read, so the measurements cannot be checked against the photo</source>
        <translation>{file}: no se puede leer el archivo de imagen, así que las mediciones no se pueden cotejar con la fotografía</translation>
    </message>
    <message>
        <source>no SHA-256 is recorded for the image, so it cannot be verified (the file&apos;s SHA-256 is {found})</source>
        <translation>no hay ningún SHA-256 registrado para la imagen, así que no se puede verificar (el SHA-256 del archivo es {found})</translation>
    </message>
    <message>
        <source>the image file is not the one the project was made with: SHA-256 {found} found, {recorded} recorded</source>
        <translation>el archivo de imagen no es aquel con el que se hizo el proyecto: SHA-256 encontrado {found}, registrado {recorded}</translation>
    </message>
    <message>
        <source>the project&apos;s lines solved alone give no camera ({why}): the camera is the extraction&apos;s, without the lens&apos;s σ</source>
        <translation>las líneas del proyecto, resueltas solas, no dan cámara ({why}): la cámara es la de la extracción, sin la σ del objetivo</translation>
    </message>
    <message>
        <source>the image could not be read</source>
        <translation>no se pudo leer la imagen</translation>
    </message>
    <message>
        <source>the photos and their marks do not fix every unknown (add shared points, a reference or a floor point)</source>
        <translation>las fotos y sus marcas no determinan todas las incógnitas (añada puntos comunes, una referencia o un punto del suelo)</translation>
    </message>
    <message>
        <source>k1 = {k1} ± {sk1} ({told}), {k2}, from {n_segments} segments of the photo along the drawn lines and the drawn lines</source>
        <translation>k1 = {k1} ± {sk1} ({told}), {k2}, a partir de {n_segments} segmentos de la foto a lo largo de las líneas trazadas y de las propias líneas trazadas</translation>
    </message>
    <message>
        <source>a photo was solved without a scale</source>
        <translation>una foto se resolvió sin escala</translation>
    </message>
    <message>
        <source>no photo can be scaled alone: a reference needs both its points marked in one photo (with the points they are constructed from)</source>
        <translation>ninguna foto puede escalarse sola: una referencia necesita sus dos puntos marcados en una misma foto (con los puntos de los que se construyen)</translation>
    </message>
    <message>
        <source>point &quot;{value}&quot; cannot be built from any photo (its constraint chain is not marked in the photos that mark it)</source>
        <translation>el punto «{value}» no puede construirse a partir de ninguna foto (su cadena de restricciones no está marcada en las fotos que lo marcan)</translation>
    </message>
    <message>
        <source>the mark of point &quot;{point}&quot; in photo {photo} disagrees with the other observations (test statistic {T} &gt; {T_critical}, the 0.1 % level; residual {value} px); it is left out: check it</source>
        <translation>la marca del punto «{point}» en la foto {photo} discrepa de las demás observaciones (estadístico de contraste {T} &gt; {T_critical}, nivel del 0,1 %; residuo {value} px); se excluye: compruébela</translation>
    </message>
    <message>
        <source>photo {k}: its vanishing lines give no camera (two directions with two lines or more are needed)</source>
        <translation>foto {k}: sus líneas de fuga no dan cámara (se necesitan dos direcciones con dos líneas o más)</translation>
    </message>
    <message>
        <source>photo {k} marks fewer than two points the other photos place; it cannot be placed in the scene</source>
        <translation>la foto {k} marca menos de dos puntos que sitúen las demás fotos; no se puede situar en la escena</translation>
    </message>
    <message>
        <source>{value} of its marks are of points placed by the other photos; two or more are needed to place a photo in the scene</source>
        <translation>{value} de sus marcas son de puntos situados por las demás fotos; se necesitan dos o más para situar una foto en la escena</translation>
    </message>
    <message>
        <source>no turn about the vertical puts the shared points in front</source>
        <translation>ningún giro alrededor de la vertical deja los puntos comunes delante</translation>
    </message>
    <message>
        <source>{why}: k1 = 0 ± {sigma}, the prior of an unknown lens</source>
        <translation>{why}: k1 = 0 ± {sigma}, la información previa de un objetivo desconocido</translation>
    </message>
    <message>
        <source>lens distortion not known: {reason}; propagated into every sigma; give k1, k2 (with camera.k_sigma) or a camera profile from &apos;sv3dvision calibrate&apos;</source>
        <translation>distorsión del objetivo desconocida: {reason}; se propaga a cada sigma; indique k1, k2 (con camera.k_sigma) o un perfil de cámara de «sv3dvision calibrate»</translation>
    </message>
    <message>
        <source>the {n} references disagree more than the stated σ of the clicks allows (σ0 = {s0}, each reference predicted from the others): every point is taken with σ {sigma} px instead of {point_sigma_px} px</source>
        <translation>las {n} referencias discrepan más de lo que permite la σ declarada de los clics (σ0 = {s0}, cada referencia predicha a partir de las demás): cada punto se toma con σ {sigma} px en lugar de {point_sigma_px} px</translation>
    </message>
    <message>
        <source>{err}; the measurements cannot be checked against the photo</source>
        <translation>{err}; las mediciones no se pueden cotejar con la fotografía</translation>
    </message>
    <message>
        <source>{path}: image file not found</source>
        <translation>{path}: no se encuentra el archivo de imagen</translation>
    </message>
    <message>
        <source>{path}: is a folder, not an image file</source>
        <translation>{path}: es una carpeta, no un archivo de imagen</translation>
    </message>
    <message>
        <source>{path}: the file is empty</source>
        <translation>{path}: el archivo está vacío</translation>
    </message>
    <message>
        <source>{path}: the image has no pixels</source>
        <translation>{path}: la imagen no tiene píxeles</translation>
    </message>
    <message>
        <source>{path}: not an image file (or a format that cannot be read)</source>
        <translation>{path}: no es un archivo de imagen (o su formato no se puede leer)</translation>
    </message>
    <message>
        <source>{path}: the image data cannot be decoded: the file is truncated or corrupt, or its pixel format is not supported (e.g. floating-point TIFF)</source>
        <translation>{path}: no se pueden decodificar los datos de la imagen: el archivo está truncado o dañado, o su formato de píxel no se admite (p. ej. TIFF de coma flotante)</translation>
    </message>
    <message>
        <source>a line has zero length (both endpoints at the same place)</source>
        <translation>una línea tiene longitud nula (ambos extremos en el mismo lugar)</translation>
    </message>
    <message>
        <source>a reference distance joins two coincident points</source>
        <translation>una distancia de referencia une dos puntos coincidentes</translation>
    </message>
    <message>
        <source>a vanishing point needs at least 2 lines, got {value}</source>
        <translation>un punto de fuga necesita al menos 2 líneas; hay {value}</translation>
    </message>
    <message>
        <source>all lines of this direction lie on one image line; the vanishing point is undetermined</source>
        <translation>todas las líneas de esta dirección están sobre una misma recta de la imagen; el punto de fuga queda indeterminado</translation>
    </message>
    <message>
        <source>an angle needs two segments of non-zero length</source>
        <translation>un ángulo necesita dos segmentos de longitud no nula</translation>
    </message>
    <message>
        <source>an angle takes 3 points (vertex in the middle) or 4 (two segments)</source>
        <translation>un ángulo lleva 3 puntos (el vértice en medio) o 4 (dos segmentos)</translation>
    </message>
    <message>
        <source>an area needs at least 3 points</source>
        <translation>un área necesita al menos 3 puntos</translation>
    </message>
    <message>
        <source>at least two vanishing directions with two or more lines each are needed to calibrate the camera</source>
        <translation>para calibrar la cámara se necesitan al menos dos direcciones de fuga con dos o más líneas cada una</translation>
    </message>
    <message>
        <source>automatic lines: {message}</source>
        <translation>líneas automáticas: {message}</translation>
    </message>
    <message>
        <source>control point &quot;{pid}&quot; has no known xyz</source>
        <translation>el punto de control «{pid}» no tiene xyz conocidas</translation>
    </message>
    <message>
        <source>direction {a} has only one line; a vanishing point needs two</source>
        <translation>la dirección {a} tiene una sola línea; un punto de fuga necesita dos</translation>
    </message>
    <message>
        <source>estimated from the straightness of the longest edges alone</source>
        <translation>estimado solo a partir de la rectitud de los bordes más largos</translation>
    </message>
    <message>
        <source>every horizontal vanishing point is at infinity along the horizon: its height is not fixed</source>
        <translation>todos los puntos de fuga horizontales están en el infinito a lo largo del horizonte: su altura no queda fijada</translation>
    </message>
    <message>
        <source>face &quot;{id}&quot; has no points</source>
        <translation>la cara «{id}» no tiene puntos</translation>
    </message>
    <message>
        <source>face &quot;{id}&quot;: point &quot;{pid}&quot; has no 3-D position</source>
        <translation>cara «{id}»: el punto «{pid}» no tiene posición 3D</translation>
    </message>
    <message>
        <source>face &quot;{name}&quot; is not entirely in front of the camera</source>
        <translation>la cara «{name}» no está entera delante de la cámara</translation>
    </message>
    <message>
        <source>face &quot;{name}&quot; needs at least 3 vertices</source>
        <translation>la cara «{name}» necesita al menos 3 vértices</translation>
    </message>
    <message>
        <source>face &quot;{name}&quot;: its vertices are collinear</source>
        <translation>cara «{name}»: sus vértices están alineados</translation>
    </message>
    <message>
        <source>face &quot;{name}&quot;: its vertices are not on one plane (a vertex is {value} mm off the best plane)</source>
        <translation>cara «{name}»: sus vértices no están en un mismo plano (un vértice dista {value} mm del plano de mejor ajuste)</translation>
    </message>
    <message>
        <source>face skipped: the recorded face &quot;{fid}&quot; is no longer proposed by the solution (its points moved or were removed)</source>
        <translation>cara omitida: la solución ya no propone la cara registrada «{fid}» (sus puntos se movieron o se eliminaron)</translation>
    </message>
    <message>
        <source>face skipped: {err}</source>
        <translation>cara omitida: {err}</translation>
    </message>
    <message>
        <source>fewer than two directions are supported by at least 2 segments of {support_length_px} px or more; the lines found do not fix a camera</source>
        <translation>menos de dos direcciones tienen el apoyo de al menos 2 segmentos de {support_length_px} px o más; las líneas encontradas no determinan una cámara</translation>
    </message>
    <message>
        <source>fewer than two directions were found; the camera cannot be calibrated</source>
        <translation>se encontraron menos de dos direcciones; no se puede calibrar la cámara</translation>
    </message>
    <message>
        <source>k1 = {k1} (sigma {sigma_k1}) left at 0: the lines agree less with a Manhattan frame once corrected (score {score} -&gt; {score2})</source>
        <translation>k1 = {k1} (sigma {sigma_k1}) se deja en 0: una vez corregidas, las líneas concuerdan peor con un sistema Manhattan (puntuación {score} -&gt; {score2})</translation>
    </message>
    <message>
        <source>k1 = {k1} (sigma {sk1}) from the straightness of the longest edges is not significant or implausible ({value} % at the image corner); left at 0</source>
        <translation>k1 = {k1} (sigma {sk1}), obtenido de la rectitud de los bordes más largos, no es significativo o no es verosímil ({value} % en la esquina de la imagen); se deja en 0</translation>
    </message>
    <message>
        <source>k1 = {k1} (sigma {sk1}) is not significant or implausible ({value} % at the image corner); left at 0</source>
        <translation>k1 = {k1} (sigma {sk1}) no es significativo o no es verosímil ({value} % en la esquina de la imagen); se deja en 0</translation>
    </message>
    <message>
        <source>k1 = {k1} ± {sk1} ({told}) from {n_segments} segments of the photo along the drawn lines; k2 = 0</source>
        <translation>k1 = {k1} ± {sk1} ({told}) a partir de {n_segments} segmentos de la foto a lo largo de las líneas trazadas; k2 = 0</translation>
    </message>
    <message>
        <source>measurement &quot;{id}&quot; ({kind}) has {value} points</source>
        <translation>la medición «{id}» ({kind}) tiene {value} puntos</translation>
    </message>
    <message>
        <source>no covariance is known</source>
        <translation>no se conoce ninguna covarianza</translation>
    </message>
    <message>
        <source>no lines for {value} and the image cannot be read to extract them</source>
        <translation>no hay líneas para {value} y la imagen no se puede leer para extraerlas</translation>
    </message>
    <message>
        <source>no lines found automatically for {value}</source>
        <translation>no se encontraron líneas automáticamente para {value}</translation>
    </message>
    <message>
        <source>no lines found for direction {ax}</source>
        <translation>no se encontraron líneas para la dirección {ax}</translation>
    </message>
    <message>
        <source>no reference distance (or two control points): position and scale are unknown</source>
        <translation>no hay distancia de referencia (ni dos puntos de control): la posición y la escala son desconocidas</translation>
    </message>
    <message>
        <source>no reference distance: the camera position, the points and all lengths, heights and areas are unknown (angles are still measured)</source>
        <translation>no hay distancia de referencia: la posición de la cámara, los puntos y todas las longitudes, alturas y áreas son desconocidas (los ángulos sí se miden)</translation>
    </message>
    <message>
        <source>no three orthogonal directions could be formed from the segments</source>
        <translation>no se pudieron formar tres direcciones ortogonales con los segmentos</translation>
    </message>
    <message>
        <source>only {value} straight segments longer than {min_length_px} px were found; at least 6 are needed</source>
        <translation>solo se encontraron {value} segmentos rectos de más de {min_length_px} px; se necesitan al menos 6</translation>
    </message>
    <message>
        <source>only {value} straight segments were found; at least 6 are needed</source>
        <translation>solo se encontraron {value} segmentos rectos; se necesitan al menos 6</translation>
    </message>
    <message>
        <source>point &quot;{bad}&quot; is (almost) at the horizon of its plane or parallel to it: its position is undetermined and it is left out</source>
        <translation>el punto «{bad}» está (casi) en el horizonte de su plano o es paralelo a él: su posición queda indeterminada y se excluye</translation>
    </message>
    <message>
        <source>point &quot;{pid}&quot; refers to an unknown point &quot;{q}&quot;</source>
        <translation>el punto «{pid}» remite a un punto desconocido «{q}»</translation>
    </message>
    <message>
        <source>point &quot;{pid}&quot; would lie behind the camera</source>
        <translation>el punto «{pid}» quedaría detrás de la cámara</translation>
    </message>
    <message>
        <source>point &quot;{pid}&quot; would lie behind the camera on its plane (for a floor point: it is above the horizon)</source>
        <translation>el punto «{pid}» quedaría detrás de la cámara en su plano (en un punto del suelo: está por encima del horizonte)</translation>
    </message>
    <message>
        <source>point &quot;{pid}&quot;: the two points of its wall are on one vertical line</source>
        <translation>punto «{pid}»: los dos puntos de su pared están sobre una misma vertical</translation>
    </message>
    <message>
        <source>point &quot;{pid}&quot;: unknown constraint &quot;{on}&quot;</source>
        <translation>punto «{pid}»: restricción desconocida «{on}»</translation>
    </message>
    <message>
        <source>reference {value} has a length of {length} m; it must be positive</source>
        <translation>la referencia {value} tiene una longitud de {length} m; debe ser positiva</translation>
    </message>
    <message>
        <source>the analysis broke down numerically ({name}: {e})</source>
        <translation>el análisis falló numéricamente ({name}: {e})</translation>
    </message>
    <message>
        <source>the camera profile {path} is not found; the values recorded in the project are used</source>
        <translation>no se encuentra el perfil de cámara {path}; se usan los valores registrados en el proyecto</translation>
    </message>
    <message>
        <source>the camera profile {path} is not the one the project was made with (SHA-256 {found} found, {sha256} recorded); the values recorded in the project are used</source>
        <translation>el perfil de cámara {path} no es aquel con el que se hizo el proyecto (SHA-256 encontrado {found}, registrado {sha256}); se usan los valores registrados en el proyecto</translation>
    </message>
    <message>
        <source>the camera&apos;s horizon (from its focal length, which assumes X and Y are orthogonal) and the line through the horizontal vanishing points given the vertical disagree by {value} px at the photo&apos;s edges (confidence {confidence}): the streets or walls taken as X and Y may not be at right angles, or a direction is wrong; the focal length and the camera angles rest on that assumption, and the horizon&apos;s interval has been widened to cover the disagreement</source>
        <translation>el horizonte de la cámara (según su distancia focal, que supone X e Y ortogonales) y la recta por los puntos de fuga horizontales dada la vertical discrepan {value} px en los bordes de la foto (confianza {confidence}): puede que las calles o paredes tomadas como X e Y no formen ángulo recto, o que una dirección sea errónea; la distancia focal y los ángulos de la cámara se basan en esa hipótesis, y el intervalo del horizonte se ha ampliado para cubrir la discrepancia</translation>
    </message>
    <message>
        <source>the extraction was cancelled</source>
        <translation>se canceló la extracción</translation>
    </message>
    <message>
        <source>the horizon is (nearly) vertical in the photo or at infinity (the camera is rolled by about 90 degrees or looks straight up or down): it does not cross the left and right edges at a defined height</source>
        <translation>el horizonte es (casi) vertical en la foto o está en el infinito (la cámara está girada unos 90 grados o mira justo hacia arriba o hacia abajo): no corta los bordes izquierdo y derecho a una altura definida</translation>
    </message>
    <message>
        <source>the horizontal vanishing points do not lie on one horizon within their σ (confidence {p_fit}; the furthest, {name}, is {value} σ off): some lines taken as horizontal are not (a sloping road or roof, a wrong direction); the horizon&apos;s interval has been widened to cover the scatter</source>
        <translation>los puntos de fuga horizontales no están sobre un mismo horizonte dentro de su σ (confianza {p_fit}; el más alejado, {name}, se desvía {value} σ): algunas líneas tomadas como horizontales no lo son (una calle o un tejado en pendiente, una dirección errónea); el intervalo del horizonte se ha ampliado para cubrir la dispersión</translation>
    </message>
    <message>
        <source>the image is (nearly) uniform: there are no edges to find</source>
        <translation>la imagen es (casi) uniforme: no hay bordes que encontrar</translation>
    </message>
    <message>
        <source>the image is {W}x{H} px; at least {MIN_IMAGE_SIDE} px a side is needed</source>
        <translation>la imagen mide {W}x{H} px; se necesitan al menos {MIN_IMAGE_SIDE} px de lado</translation>
    </message>
    <message>
        <source>the image is {width}x{height} pixels but the project recorded {width2}x{height2}; the recorded size is used</source>
        <translation>la imagen mide {width}x{height} píxeles pero el proyecto registró {width2}x{height2}; se usa el tamaño registrado</translation>
    </message>
    <message>
        <source>the image size must be positive</source>
        <translation>el tamaño de la imagen debe ser positivo</translation>
    </message>
    <message>
        <source>the lines do not fix a vanishing point</source>
        <translation>las líneas no determinan un punto de fuga</translation>
    </message>
    <message>
        <source>the lines do not fix a vanishing point (singular normal equations)</source>
        <translation>las líneas no determinan un punto de fuga (ecuaciones normales singulares)</translation>
    </message>
    <message>
        <source>the lines lost a vanishing point</source>
        <translation>las líneas perdieron un punto de fuga</translation>
    </message>
    <message>
        <source>the lines of direction {a} disagree by {rms_px} px RMS around their vanishing point; check for lines of another direction</source>
        <translation>las líneas de la dirección {a} discrepan {rms_px} px RMS alrededor de su punto de fuga; compruebe si hay líneas de otra dirección</translation>
    </message>
    <message>
        <source>the lines of {ax} alone put its vanishing point {dev} deg away from the direction orthogonal to the other two; the latter is used, with its σ widened</source>
        <translation>las líneas de {ax} por sí solas sitúan su punto de fuga a {dev} grados de la dirección ortogonal a las otras dos; se usa esta última, con su σ ampliada</translation>
    </message>
    <message>
        <source>the orientation needs at least two vanishing points</source>
        <translation>la orientación necesita al menos dos puntos de fuga</translation>
    </message>
    <message>
        <source>the point constraints form a cycle: {cyc}</source>
        <translation>las restricciones de los puntos forman un ciclo: {cyc}</translation>
    </message>
    <message>
        <source>the propagated covariance is not finite</source>
        <translation>la covarianza propagada no es finita</translation>
    </message>
    <message>
        <source>the ray of point &quot;{pid}&quot; is parallel to its plane</source>
        <translation>el rayo del punto «{pid}» es paralelo a su plano</translation>
    </message>
    <message>
        <source>the ray of point &quot;{pid}&quot; is vertical: no height can be read</source>
        <translation>el rayo del punto «{pid}» es vertical: no se puede leer ninguna altura</translation>
    </message>
    <message>
        <source>the references and control points do not fix the camera position</source>
        <translation>las referencias y los puntos de control no determinan la posición de la cámara</translation>
    </message>
    <message>
        <source>the segments do not show two or more orthogonal directions</source>
        <translation>los segmentos no muestran dos o más direcciones ortogonales</translation>
    </message>
    <message>
        <source>the straightness of the longest edges suggested k1 = {k1} (sigma {sigma_k1}), but the lines of the frame found after that correction do not confirm it; left at 0</source>
        <translation>la rectitud de los bordes más largos sugería k1 = {k1} (sigma {sigma_k1}), pero las líneas del sistema encontrado tras esa corrección no lo confirman; se deja en 0</translation>
    </message>
    <message>
        <source>too little evidence: {value} long segments with edge points (need {PLUMB_MIN_LINES})</source>
        <translation>datos insuficientes: {value} segmentos largos con puntos de borde (se necesitan {PLUMB_MIN_LINES})</translation>
    </message>
    <message>
        <source>too little evidence: {value} segments with edge points in {value2} direction(s) (need {min_lines} in 2)</source>
        <translation>datos insuficientes: {value} segmentos con puntos de borde en {value2} direcciones (se necesitan {min_lines} en 2)</translation>
    </message>
    <message>
        <source>within its uncertainty the horizon could be vertical in the photo or at infinity (σ of the cosine between the image&apos;s vertical and the scene&apos;s is {value} % of its value): a first-order σ of its heights would mislead</source>
        <translation>dentro de su incertidumbre, el horizonte podría ser vertical en la foto o estar en el infinito (la σ del coseno entre la vertical de la imagen y la de la escena es el {value} % de su valor): una σ de primer orden de sus alturas induciría a error</translation>
    </message>
    <message>
        <source>{n_out} line(s) of direction {a} were rejected as outliers</source>
        <translation>se rechazaron como atípicas {n_out} línea(s) de la dirección {a}</translation>
    </message>
    <message>
        <source>above the image</source>
        <translation>por encima de la imagen</translation>
    </message>
    <message>
        <source>below the image</source>
        <translation>por debajo de la imagen</translation>
    </message>
    <message>
        <source>crosses the image</source>
        <translation>cruza la imagen</translation>
    </message>
</context>
<context>
    <name>Prompts</name>
    <message>
        <source>Images (*.jpg *.jpeg *.png *.tif *.tiff *.bmp *.webp);;All files (*)</source>
        <translation>Imágenes (*.jpg *.jpeg *.png *.tif *.tiff *.bmp *.webp);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>The project has unsaved changes.</source>
        <translation>El proyecto tiene cambios sin guardar.</translation>
    </message>
    <message>
        <source>Save them before closing it?</source>
        <translation>¿Guardarlos antes de cerrarlo?</translation>
    </message>
    <message>
        <source>Face</source>
        <translation>Cara</translation>
    </message>
    <message>
        <source>Name of the new face:</source>
        <translation>Nombre de la cara nueva:</translation>
    </message>
    <message>
        <source>Rename</source>
        <translation>Cambiar nombre</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Eliminar</translation>
    </message>
    <message>
        <source>Keep</source>
        <translation>Conservar</translation>
    </message>
    <message>
        <source>An autosave file cannot be read.</source>
        <translation>No se puede leer un archivo de guardado automático.</translation>
    </message>
    <message>
        <source>{error}

Delete it, or keep it to look at later ({path})?</source>
        <translation>{error}

¿Eliminarlo, o conservarlo para examinarlo más tarde ({path})?</translation>
    </message>
    <message>
        <source>an unknown time</source>
        <translation>una hora desconocida</translation>
    </message>
    <message>
        <source>sv3dvision ended without saving {title}.</source>
        <translation>sv3dvision terminó sin guardar {title}.</translation>
    </message>
    <message>
        <source>this computer</source>
        <translation>este ordenador</translation>
    </message>
    <message>
        <source>Its changes were autosaved at {when} (UTC) on {host}.

The project file was saved again after that: the autosave may be older than the file.

Recover them? They will be shown as unsaved changes (Undo returns to the file).</source>
        <translation>Sus cambios se guardaron automáticamente el {when} (UTC) en {host}.

El archivo del proyecto se volvió a guardar después: el guardado automático puede ser más antiguo que el archivo.

¿Recuperarlos? Se mostrarán como cambios sin guardar (Deshacer vuelve al archivo).</translation>
    </message>
    <message>
        <source>Its changes were autosaved at {when} (UTC) on {host}.

Recover them? They will be shown as unsaved changes (Undo returns to the file).</source>
        <translation>Sus cambios se guardaron automáticamente el {when} (UTC) en {host}.

¿Recuperarlos? Se mostrarán como cambios sin guardar (Deshacer vuelve al archivo).</translation>
    </message>
    <message>
        <source>Recover</source>
        <translation>Recuperar</translation>
    </message>
    <message>
        <source>Discard the changes</source>
        <translation>Descartar los cambios</translation>
    </message>
    <message>
        <source>Later</source>
        <translation>Más tarde</translation>
    </message>
    <message>
        <source>The photo {name} is not where the project says.</source>
        <translation>La foto {name} no está donde indica el proyecto.</translation>
    </message>
    <message>
        <source>Expected at {path}.

Locate it? The file you choose is checked against the SHA-256 the project recorded.</source>
        <translation>Se esperaba en {path}.

¿Localizarla? El archivo que elija se coteja con el SHA-256 que registró el proyecto.</translation>
    </message>
    <message>
        <source>Locate…</source>
        <translation>Localizar…</translation>
    </message>
    <message>
        <source>Locate the photo</source>
        <translation>Localizar la foto</translation>
    </message>
    <message>
        <source>This file is not verified as the project&apos;s photo.</source>
        <translation>Este archivo no está verificado como la foto del proyecto.</translation>
    </message>
    <message>
        <source>{why}.

The positions in the project may not fit it. Use it anyway? The project will then record this file&apos;s SHA-256.</source>
        <translation>{why}.

Puede que las posiciones del proyecto no le correspondan. ¿Usarlo de todos modos? El proyecto registrará entonces el SHA-256 de este archivo.</translation>
    </message>
    <message>
        <source>Use this file anyway</source>
        <translation>Usar este archivo de todos modos</translation>
    </message>
    <message>
        <source>Choose another file</source>
        <translation>Elegir otro archivo</translation>
    </message>
</context>
<context>
    <name>QuantityEntry</name>
    <message>
        <source>The unit of a number typed without one</source>
        <translation>La unidad de un número escrito sin ella</translation>
    </message>
    <message>
        <source>= {metres}</source>
        <translation>= {metres}</translation>
    </message>
    <message>
        <source>= {typed} {unit} = {metres}</source>
        <translation>= {typed} {unit} = {metres}</translation>
    </message>
</context>
<context>
    <name>ReferenceChecks</name>
    <message>
        <source>{length} is outside 1 mm – 1 km: check the unit and the decimal mark.</source>
        <translation>{length} está fuera de 1 mm – 1 km: compruebe la unidad y el separador decimal.</translation>
    </message>
    <message>
        <source>Its scale is {ratio} times that of the other references: check its length, its unit and its points.</source>
        <translation>Su escala es {ratio} veces la de las demás referencias: compruebe su longitud, su unidad y sus puntos.</translation>
    </message>
    <message>
        <source>The references put the camera {height} above the floor: check their lengths and units.</source>
        <translation>Las referencias sitúan la cámara a {height} sobre el suelo: compruebe sus longitudes y unidades.</translation>
    </message>
    <message>
        <source>reference {a} – {b}: {why}</source>
        <translation>referencia {a} – {b}: {why}</translation>
    </message>
</context>
<context>
    <name>ReferenceDialog</name>
    <message>
        <source>tape measure on site</source>
        <translation>cinta métrica en el lugar</translation>
    </message>
    <message>
        <source>laser distance meter on site</source>
        <translation>medidor láser de distancias en el lugar</translation>
    </message>
    <message>
        <source>manufacturer&apos;s specification</source>
        <translation>especificación del fabricante</translation>
    </message>
    <message>
        <source>building plan</source>
        <translation>plano del edificio</translation>
    </message>
    <message>
        <source>standard dimension (not measured)</source>
        <translation>dimensión normalizada (no medida)</translation>
    </message>
    <message>
        <source>Reference distance</source>
        <translation>Distancia de referencia</translation>
    </message>
    <message>
        <source>e.g. 0.914, 91.4 cm or 3 ft</source>
        <translation>p. ej. 0,914, 91,4 cm o 3 ft</translation>
    </message>
    <message>
        <source>The known length: . or , is the decimal mark; m, cm, mm, ft, in</source>
        <translation>La longitud conocida: . o , como separador decimal; m, cm, mm, ft, in</translation>
    </message>
    <message>
        <source>e.g. 2 mm for a tape measure</source>
        <translation>p. ej. 2 mm para una cinta métrica</translation>
    </message>
    <message>
        <source>How far the length may be off; 0 if exact</source>
        <translation>Cuánto puede desviarse la longitud; 0 si es exacta</translation>
    </message>
    <message>
        <source>Standard deviation of the length: how far it may be off (2 mm for a tape, 0 for an exact specification)</source>
        <translation>Desviación típica de la longitud: cuánto puede desviarse (2 mm para una cinta, 0 para una especificación exacta)</translation>
    </message>
    <message>
        <source>where the length comes from</source>
        <translation>de dónde procede la longitud</translation>
    </message>
    <message>
        <source>From point</source>
        <translation>Desde el punto</translation>
    </message>
    <message>
        <source>To point</source>
        <translation>Hasta el punto</translation>
    </message>
    <message>
        <source>Length</source>
        <translation>Longitud</translation>
    </message>
    <message>
        <source>σ</source>
        <translation>σ</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Fuente</translation>
    </message>
    <message>
        <source>Choose two different points.</source>
        <translation>Elija dos puntos distintos.</translation>
    </message>
    <message>
        <source>Length: {why}</source>
        <translation>Longitud: {why}</translation>
    </message>
    <message>
        <source>σ: {why}</source>
        <translation>σ: {why}</translation>
    </message>
</context>
<context>
    <name>ReferenceOverlay</name>
    <message>
        <source>ref {length}</source>
        <translation>ref. {length}</translation>
    </message>
</context>
<context>
    <name>ReferencesTable</name>
    <message>
        <source>Between</source>
        <translation>Entre</translation>
    </message>
    <message>
        <source>The two points of the known distance</source>
        <translation>Los dos puntos de la distancia conocida</translation>
    </message>
    <message>
        <source>Length</source>
        <translation>Longitud</translation>
    </message>
    <message>
        <source>The known length (double-click to edit; 0.914, 0,914 or 91.4 cm)</source>
        <translation>La longitud conocida (doble clic para editar; 0.914, 0,914 o 91,4 cm)</translation>
    </message>
    <message>
        <source>σ</source>
        <translation>σ</translation>
    </message>
    <message>
        <source>Standard deviation of the length (double-click)</source>
        <translation>Desviación típica de la longitud (doble clic)</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Unidad</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Fuente</translation>
    </message>
    <message>
        <source>Where the length comes from (double-click)</source>
        <translation>De dónde procede la longitud (doble clic)</translation>
    </message>
    <message>
        <source>Computed</source>
        <translation>Calculada</translation>
    </message>
    <message>
        <source>The length between the two points in the solution</source>
        <translation>La longitud entre los dos puntos en la solución</translation>
    </message>
    <message>
        <source>Residual</source>
        <translation>Residuo</translation>
    </message>
    <message>
        <source>Computed − given: how far the solution is from this reference (0 with one reference, which fixes the scale)</source>
        <translation>Calculada − dada: cuánto se aparta la solución de esta referencia (0 con una sola referencia, que fija la escala)</translation>
    </message>
    <message>
        <source>Check</source>
        <translation>Comprobación</translation>
    </message>
    <message>
        <source>Plausibility: 1 mm – 1 km, the scale of the other references, the camera height</source>
        <translation>Verosimilitud: 1 mm – 1 km, la escala de las demás referencias, la altura de la cámara</translation>
    </message>
    <message>
        <source>OK</source>
        <translation>Correcta</translation>
    </message>
    <message>
        <source>Not stated: double-click to say where the length comes from</source>
        <translation>No consta: doble clic para indicar de dónde procede la longitud</translation>
    </message>
    <message>
        <source>Not changed: {why}</source>
        <translation>No se ha cambiado: {why}</translation>
    </message>
    <message>
        <source>No reference yet: the Reference tool (R) gives the photo its scale.</source>
        <translation>Todavía no hay referencias: la herramienta Referencia (R) da la escala a la foto.</translation>
    </message>
    <message>
        <source>Edit…</source>
        <translation>Editar…</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Eliminar</translation>
    </message>
</context>
<context>
    <name>ReportDialog</name>
    <message>
        <source>Report</source>
        <translation>Informe</translation>
    </message>
    <message>
        <source>e.g. 2024-0173</source>
        <translation>p. ej. 2024-0173</translation>
    </message>
    <message>
        <source>e.g. Height of the person in photo 12</source>
        <translation>p. ej. Estatura de la persona en la foto 12</translation>
    </message>
    <message>
        <source>name of the examiner</source>
        <translation>nombre del perito</translation>
    </message>
    <message>
        <source>Case</source>
        <translation>Caso</translation>
    </message>
    <message>
        <source>Title</source>
        <translation>Título</translation>
    </message>
    <message>
        <source>Examiner</source>
        <translation>Perito</translation>
    </message>
    <message>
        <source>Choose the PDF…</source>
        <translation>Elegir el PDF…</translation>
    </message>
</context>
<context>
    <name>SessionGuard</name>
    <message>
        <source>Recovered the autosaved changes: save to keep them</source>
        <translation>Se recuperaron los cambios guardados automáticamente: guarde para conservarlos</translation>
    </message>
    <message>
        <source>{message}. Save and reopen the project to show it.</source>
        <translation>{message}. Guarde y vuelva a abrir el proyecto para mostrarla.</translation>
    </message>
</context>
<context>
    <name>SolveScheduler</name>
    <message>
        <source>the solver failed unexpectedly; please report this: {error}</source>
        <translation>el cálculo falló de forma inesperada; por favor, informe de ello: {error}</translation>
    </message>
</context>
<context>
    <name>Units</name>
    <message>
        <source>{size} {unit} ({n} bytes)</source>
        <translation>{size} {unit} ({n} bytes)</translation>
    </message>
    <message numerus="yes">
        <source>%n bytes</source>
        <translation>
            <numerusform>%n byte</numerusform>
            <numerusform>%n bytes</numerusform>
        </translation>
    </message>
    <message>
        <source>Type a length, e.g. 0.914 or 91.4 cm.</source>
        <translation>Escriba una longitud, p. ej. 0,914 o 91,4 cm.</translation>
    </message>
    <message>
        <source>“{text}” has more than one decimal mark: write it with one (. or ,) and no thousands separator.</source>
        <translation>«{text}» tiene más de un separador decimal: escríbala con uno solo (. o ,) y sin separador de miles.</translation>
    </message>
    <message>
        <source>“{text}” is not a length: use digits, one decimal mark and a unit (m, cm, mm, ft, in).</source>
        <translation>«{text}» no es una longitud: use cifras, un separador decimal y una unidad (m, cm, mm, ft, in).</translation>
    </message>
    <message>
        <source>Feet and inches go feet first, as in 5 ft 3 in.</source>
        <translation>Pies y pulgadas se escriben con los pies primero, como en 5 ft 3 in.</translation>
    </message>
    <message>
        <source>A length must be greater than zero.</source>
        <translation>Una longitud debe ser mayor que cero.</translation>
    </message>
    <message>
        <source>A standard deviation cannot be negative.</source>
        <translation>Una desviación típica no puede ser negativa.</translation>
    </message>
</context>
<context>
    <name>View3D</name>
    <message>
        <source>Mode</source>
        <translation>Modo</translation>
    </message>
    <message>
        <source>Overview</source>
        <translation>Vista general</translation>
    </message>
    <message>
        <source>From behind the camera</source>
        <translation>Desde detrás de la cámara</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Cámara</translation>
    </message>
    <message>
        <source>From the camera: the photo lines up with the 3-D scene</source>
        <translation>Desde la cámara: la foto coincide con la escena 3D</translation>
    </message>
    <message>
        <source>Along X</source>
        <translation>A lo largo de X</translation>
    </message>
    <message>
        <source>Along Y</source>
        <translation>A lo largo de Y</translation>
    </message>
    <message>
        <source>From above</source>
        <translation>Desde arriba</translation>
    </message>
    <message>
        <source>Planes</source>
        <translation>Planos</translation>
    </message>
    <message>
        <source>floor, walls and measured polygons reconstructed from the photo</source>
        <translation>suelo, paredes y polígonos medidos reconstruidos a partir de la foto</translation>
    </message>
    <message>
        <source>wireframe</source>
        <translation>alambre</translation>
    </message>
    <message>
        <source>shaded</source>
        <translation>sombreado</translation>
    </message>
    <message>
        <source>textured</source>
        <translation>texturizado</translation>
    </message>
</context>
<context>
    <name>report</name>
    <message>
        <source>page {n} of {total}</source>
        <translation>página {n} de {total}</translation>
    </message>
    <message>
        <source>INTEGRITY CHECK FAILED</source>
        <translation>FALLÓ LA COMPROBACIÓN DE INTEGRIDAD</translation>
    </message>
    <message>
        <source>The results below must not be relied on until the photograph is verified against its recorded SHA-256.</source>
        <translation>No debe confiarse en los resultados siguientes hasta que la fotografía se verifique con su SHA-256 registrado.</translation>
    </message>
    <message>
        <source>The scene&apos;s three edge directions X, Y (horizontal) and Z (vertical) are taken as mutually perpendicular (a Manhattan scene); the floor is the plane Z = 0.</source>
        <translation>Las tres direcciones de aristas de la escena, X, Y (horizontales) y Z (vertical), se consideran perpendiculares entre sí (una escena Manhattan); el suelo es el plano Z = 0.</translation>
    </message>
    <message>
        <source>integrity</source>
        <translation>integridad</translation>
    </message>
    <message>
        <source>Photogrammetric measurement report</source>
        <translation>Informe pericial de medición fotogramétrica</translation>
    </message>
    <message>
        <source>the image file is the one the project was made with</source>
        <translation>el archivo de imagen es aquel con el que se hizo el proyecto</translation>
    </message>
    <message>
        <source>FAILED: see the box above and the warnings</source>
        <translation>FALLIDA: véanse el recuadro superior y los avisos</translation>
    </message>
    <message>
        <source>Signature</source>
        <translation>Firma</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>Fecha</translation>
    </message>
    <message>
        <source>The principal point was given by the user and held fixed.</source>
        <translation>El punto principal lo indicó el usuario y se mantuvo fijo.</translation>
    </message>
    <message>
        <source>the camera is not known</source>
        <translation>la cámara no es conocida</translation>
    </message>
    <message>
        <source>left</source>
        <translation>izquierdo</translation>
    </message>
    <message>
        <source>right</source>
        <translation>derecho</translation>
    </message>
    <message>
        <source>unit</source>
        <translation>unidad</translation>
    </message>
    <message>
        <source>error</source>
        <translation>error</translation>
    </message>
    <message>
        <source>warning</source>
        <translation>aviso</translation>
    </message>
    <message>
        <source>X lines</source>
        <translation>líneas X</translation>
    </message>
    <message>
        <source>Y lines</source>
        <translation>líneas Y</translation>
    </message>
    <message>
        <source>Z lines</source>
        <translation>líneas Z</translation>
    </message>
    <message>
        <source>measurement</source>
        <translation>medición</translation>
    </message>
    <message>
        <source>reference (dashed)</source>
        <translation>referencia (discontinua)</translation>
    </message>
    <message>
        <source>point (white ring)</source>
        <translation>punto (anillo blanco)</translation>
    </message>
    <message>
        <source>Case</source>
        <translation>Caso</translation>
    </message>
    <message>
        <source>Examiner</source>
        <translation>Perito</translation>
    </message>
    <message>
        <source>Organisation</source>
        <translation>Organismo</translation>
    </message>
    <message>
        <source>Date and time</source>
        <translation>Fecha y hora</translation>
    </message>
    <message>
        <source>Program</source>
        <translation>Programa</translation>
    </message>
    <message>
        <source>Image file</source>
        <translation>Archivo de imagen</translation>
    </message>
    <message>
        <source>Image size</source>
        <translation>Tamaño de la imagen</translation>
    </message>
    <message>
        <source>SHA-256 (recorded)</source>
        <translation>SHA-256 (registrado)</translation>
    </message>
    <message>
        <source>SHA-256 (found)</source>
        <translation>SHA-256 (encontrado)</translation>
    </message>
    <message>
        <source>Integrity</source>
        <translation>Integridad</translation>
    </message>
    <message>
        <source>Warnings and problems</source>
        <translation>Avisos y problemas</translation>
    </message>
    <message>
        <source>Measurements</source>
        <translation>Mediciones</translation>
    </message>
    <message>
        <source>image not available</source>
        <translation>imagen no disponible</translation>
    </message>
    <message>
        <source>Figure 1. The photograph with what was used</source>
        <translation>Figura 1. La fotografía con los elementos utilizados</translation>
    </message>
    <message>
        <source>Reference distances</source>
        <translation>Distancias de referencia</translation>
    </message>
    <message>
        <source>3-D points</source>
        <translation>Puntos 3D</translation>
    </message>
    <message>
        <source>Method and assumptions</source>
        <translation>Método e hipótesis</translation>
    </message>
    <message>
        <source>Reproducibility</source>
        <translation>Reproducibilidad</translation>
    </message>
    <message>
        <source>Project file</source>
        <translation>Archivo del proyecto</translation>
    </message>
    <message>
        <source>SHA-256 of the project file</source>
        <translation>SHA-256 del archivo del proyecto</translation>
    </message>
    <message>
        <source>Command that reproduces the numbers</source>
        <translation>Orden que reproduce los resultados</translation>
    </message>
    <message>
        <source>Audit-log entry</source>
        <translation>Entrada del registro de auditoría</translation>
    </message>
    <message>
        <source>Attestation</source>
        <translation>Declaración del perito</translation>
    </message>
    <message>
        <source>Only two vanishing points were usable: the principal point is assumed at the centre of the image.</source>
        <translation>Solo se pudieron usar dos puntos de fuga: se supone el punto principal en el centro de la imagen.</translation>
    </message>
    <message>
        <source>The principal point was estimated as the orthocentre of the vanishing-point triangle; the pixels are assumed square, without skew.</source>
        <translation>El punto principal se estimó como el ortocentro del triángulo de los puntos de fuga; se suponen píxeles cuadrados, sin oblicuidad.</translation>
    </message>
    <message>
        <source>No lens distortion was entered: the lens is assumed free of distortion (k1 = k2 = 0).</source>
        <translation>No se introdujo distorsión del objetivo: se supone un objetivo sin distorsión (k1 = k2 = 0).</translation>
    </message>
    <message>
        <source>Legend:</source>
        <translation>Leyenda:</translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation>no registrado</translation>
    </message>
    <message>
        <source>image not readable</source>
        <translation>imagen ilegible</translation>
    </message>
    <message>
        <source>Figure 2. The points of each measurement, zoomed</source>
        <translation>Figura 2. Los puntos de cada medición, ampliados</translation>
    </message>
    <message>
        <source>Vanishing points</source>
        <translation>Puntos de fuga</translation>
    </message>
    <message>
        <source>Repeated measurements</source>
        <translation>Mediciones repetidas</translation>
    </message>
    <message>
        <source>not known</source>
        <translation>desconocido</translation>
    </message>
    <message>
        <source>Lines extracted automatically</source>
        <translation>Líneas extraídas automáticamente</translation>
    </message>
    <message>
        <source>Appendix. Vanishing directions</source>
        <translation>Anexo. Direcciones de fuga</translation>
    </message>
    <message>
        <source>3-VP</source>
        <translation>3 puntos de fuga</translation>
    </message>
    <message>
        <source>2-VP</source>
        <translation>2 puntos de fuga</translation>
    </message>
    <message>
        <source>known intrinsics</source>
        <translation>parámetros internos conocidos</translation>
    </message>
    <message>
        <source>Horizon</source>
        <translation>Línea de horizonte</translation>
    </message>
    <message>
        <source>{date} {time} {zone} ({offset})</source>
        <translation>{date}, {time} {zone} ({offset})</translation>
    </message>
    <message>
        <source>Each point of a measurement in a window of 96 × 96 pixels of the photograph, enlarged three times without smoothing: the thin cross is the exact position where the point was placed, the orange lines the measurement&apos;s segments.</source>
        <translation>Cada punto de una medición en una ventana de 96 × 96 píxeles de la fotografía, ampliada tres veces sin suavizado: la cruz fina es la posición exacta donde se colocó el punto; las líneas naranjas, los segmentos de la medición.</translation>
    </message>
    <message>
        <source>None: the photograph was verified and the solve reported no warnings or problems.</source>
        <translation>Ninguno: la fotografía se verificó y el cálculo no indicó avisos ni problemas.</translation>
    </message>
    <message>
        <source>u, v: image position in pixels; X, Y, Z and their σ in metres (world frame, Z up, floor Z = 0).</source>
        <translation>u, v: posición en la imagen en píxeles; X, Y, Z y sus σ en metros (sistema de la escena, Z hacia arriba, suelo Z = 0).</translation>
    </message>
    <message>
        <source>Position in undistorted pixels with the σ and correlation of its 2 × 2 covariance. Covariance of each homogeneous unit vector (3 × 3, rows):</source>
        <translation>Posición en píxeles sin distorsión, con la σ y la correlación de su covarianza 2 × 2. Covarianza de cada vector unitario homogéneo (3 × 3, por filas):</translation>
    </message>
    <message>
        <source>Mean, standard deviation S, Student quantile t(n−1, 0.975) and the prediction half-width (1 + 1/n)^½ S t of the repeated takes; discrepancy = mean − reference value.</source>
        <translation>Media, desviación típica S, cuantil de Student t(n−1; 0,975) y semiamplitud de predicción (1 + 1/n)^½ S t de las tomas repetidas; discrepancia = media − valor de referencia.</translation>
    </message>
    <message>
        <source>I made the measurements in this report with the program, the photograph and the project file identified above, by the method and under the assumptions stated. The numbers can be reproduced with the command above.</source>
        <translation>Realicé las mediciones de este informe con el programa, la fotografía y el archivo del proyecto identificados arriba, por el método y con las hipótesis expuestas. Los resultados pueden reproducirse con la orden indicada arriba.</translation>
    </message>
    <message>
        <source>Single-image photogrammetry. Three families of parallel scene edges give three vanishing points (weighted least squares on homogeneous lines, robust reweighting); the camera&apos;s focal length and principal point follow from the vanishing points (self-calibration), its orientation from their directions. The camera position and the scale come from the reference distance(s) by Gauss–Markov least squares. Each measured point is the intersection of its image ray with a known plane or line (floor, wall, vertical through a point). Lens distortion is modelled by OpenCV&apos;s radial k1, k2. The standard deviation σ of every result is propagated to first order from the uncertainties of the vanishing points, the clicked points (σ = {sigma_px} px) and the reference lengths; the 95 % interval is value ± 1.96 σ. Values are given with σ to two significant digits and rounded to the same decimal.</source>
        <translation>Fotogrametría de imagen única. Tres familias de aristas paralelas de la escena dan tres puntos de fuga (mínimos cuadrados ponderados sobre rectas homogéneas, con reponderación robusta); la distancia focal y el punto principal de la cámara se deducen de los puntos de fuga (autocalibración), y su orientación de sus direcciones. La posición de la cámara y la escala se obtienen de la distancia o distancias de referencia por mínimos cuadrados de Gauss–Markov. Cada punto medido es la intersección de su rayo de imagen con un plano o una recta conocidos (suelo, pared, vertical por un punto). La distorsión del objetivo se modela con los coeficientes radiales k1, k2 de OpenCV. La desviación típica σ de cada resultado se propaga en primer orden a partir de las incertidumbres de los puntos de fuga, de los puntos marcados (σ = {sigma_px} px) y de las longitudes de referencia; el intervalo de confianza del 95 % es valor ± 1,96 σ. Los valores se dan con σ de dos cifras significativas y redondeados al mismo decimal.</translation>
    </message>
    <message>
        <source>The points are constrained as: {kinds}. Each constraint is an assumption about the scene (for example that a point lies on the floor).</source>
        <translation>Los puntos están restringidos así: {kinds}. Cada restricción es una hipótesis sobre la escena (por ejemplo, que un punto está en el suelo).</translation>
    </message>
    <message>
        <source>The focal length was given: {f} px.</source>
        <translation>La distancia focal era dato: {f} px.</translation>
    </message>
    <message>
        <source>The camera is the calibration in the camera profile {file} (SHA-256 {sha}): its focal length, principal point, k1 and k2 with their covariance, propagated into every result.</source>
        <translation>La cámara es la calibración del perfil de cámara {file} (SHA-256 {sha}): su distancia focal, punto principal, k1 y k2 con su covarianza, propagada a cada resultado.</translation>
    </message>
    <message>
        <source>The radial distortion was estimated from the lines: k1 = {k1}, k2 = {k2}.</source>
        <translation>La distorsión radial se estimó a partir de las líneas: k1 = {k1}; k2 = {k2}.</translation>
    </message>
    <message>
        <source>The radial distortion was given and taken as exact: k1 = {k1}, k2 = {k2}.</source>
        <translation>La distorsión radial era dato y se tomó como exacta: k1 = {k1}; k2 = {k2}.</translation>
    </message>
    <message>
        <source>No lens distortion was entered: it was measured on the photograph (k1 = {k1} ± {s1}, k2 = {k2} ± {s2}) and its uncertainty is propagated into every result.</source>
        <translation>No se introdujo distorsión del objetivo: se midió en la fotografía (k1 = {k1} ± {s1}; k2 = {k2} ± {s2}) y su incertidumbre se propaga a cada resultado.</translation>
    </message>
    <message>
        <source>The horizon is the line in the photograph at the height of the camera&apos;s eye: scene points on it are as high above the floor as the camera. Its position shows how the camera was tilted, its slope how the camera was rolled. Heights are counted in pixels downwards from the top row of pixels of the photograph (row 0).</source>
        <translation>La línea de horizonte es la recta de la fotografía a la altura del ojo de la cámara: los puntos de la escena situados sobre ella están a la misma altura sobre el suelo que la cámara. Su posición muestra la inclinación de la cámara; su pendiente, el giro de la cámara. Las alturas se cuentan en píxeles hacia abajo desde la fila superior de píxeles de la fotografía (fila 0).</translation>
    </message>
    <message>
        <source>The horizon is the line in the photograph at the height of the camera&apos;s eye: scene points on it are as high above the floor as the camera. Its position shows how the camera was tilted, its slope how the camera was rolled. Heights are counted in pixels downwards from the top row of pixels of the photograph (row 0) in the photograph corrected for lens distortion.</source>
        <translation>La línea de horizonte es la recta de la fotografía a la altura del ojo de la cámara: los puntos de la escena situados sobre ella están a la misma altura sobre el suelo que la cámara. Su posición muestra la inclinación de la cámara; su pendiente, el giro de la cámara. Las alturas se cuentan en píxeles hacia abajo desde la fila superior de píxeles de la fotografía (fila 0), en la fotografía corregida de la distorsión del objetivo.</translation>
    </message>
    <message>
        <source>The horizon&apos;s height at the edges of the photograph cannot be given: {reason}.</source>
        <translation>No puede darse la altura de la línea de horizonte en los bordes de la fotografía: {reason}.</translation>
    </message>
    <message>
        <source>At the {side} edge (column {u}) the horizon is at a height of {v} px.</source>
        <translation>En el borde {side} (columna {u}) la línea de horizonte está a una altura de {v} px.</translation>
    </message>
    <message>
        <source>At the {side} edge (column {u}) the horizon is at a height of {v} px, with a standard deviation of {s} px: with 95 % confidence it lies between {lo} px and {hi} px.</source>
        <translation>En el borde {side} (columna {u}) la línea de horizonte está a una altura de {v} px, con una desviación típica de {s} px: con una confianza del 95 % está entre {lo} px y {hi} px.</translation>
    </message>
    <message>
        <source>The horizon lies {position}: it is outside the photograph and was found by extending the lines of the scene.</source>
        <translation>La línea de horizonte queda {position}: está fuera de la fotografía y se halló prolongando las líneas de la escena.</translation>
    </message>
    <message>
        <source>No uncertainty can be given for these heights: {reason}.</source>
        <translation>No puede darse la incertidumbre de estas alturas: {reason}.</translation>
    </message>
    <message>
        <source>{where}: </source>
        <translation>{where}: </translation>
    </message>
    <message>
        <source>{w} × {h} px</source>
        <translation>{w} × {h} px</translation>
    </message>
    <message>
        <source>reference {length}</source>
        <translation>referencia {length}</translation>
    </message>
    <message>
        <source>Drawn where they were placed on the photograph. Only the vanishing lines kept by the fit are drawn ({kept} of {total}); every line, with its residual, is in the appendix.</source>
        <translation>Dibujados donde se colocaron sobre la fotografía. Solo se dibujan las líneas de fuga conservadas por el ajuste ({kept} de {total}); todas las líneas, con su residuo, figuran en el anexo.</translation>
    </message>
    <message>
        <source>Labels left out to avoid overlaps: {names}.</source>
        <translation>Etiquetas omitidas para evitar solapamientos: {names}.</translation>
    </message>
    <message>
        <source>{n} labels were left out to avoid overlaps; every name and value is in the tables.</source>
        <translation>Se omitieron {n} etiquetas para evitar solapamientos; todos los nombres y valores figuran en las tablas.</translation>
    </message>
    <message>
        <source>Camera ({mode} calibration)</source>
        <translation>Cámara (calibración con {mode})</translation>
    </message>
    <message>
        <source>{axes} (the same on every run: fixed seed)</source>
        <translation>{axes} (iguales en cada ejecución: semilla fija)</translation>
    </message>
    <message>
        <source>Direction {axis}</source>
        <translation>Dirección {axis}</translation>
    </message>
    <message>
        <source>All {n} lines of direction {axis}, numbered as in the table; kept lines in colour, rejected ones dashed grey. Lengths and residuals (the distance of a line from the vanishing point&apos;s direction) in pixels; the weight is the line&apos;s weight in the final fit.</source>
        <translation>Las {n} líneas de la dirección {axis}, numeradas como en la tabla; las conservadas en color, las rechazadas en gris discontinuo. Longitudes y residuos (la distancia de una línea a la dirección del punto de fuga) en píxeles; el peso es el peso de la línea en el ajuste final.</translation>
    </message>
    <message>
        <source>{footer} · page {n} of {total}</source>
        <translation>{footer} · página {n} de {total}</translation>
    </message>
    <message>
        <source>--strict: {where}: {message}</source>
        <translation>--strict: {where}: {message}</translation>
    </message>
    <message>
        <source>floor (Z = 0)</source>
        <translation>suelo (Z = 0)</translation>
    </message>
    <message>
        <source>known coordinates</source>
        <translation>coordenadas conocidas</translation>
    </message>
    <message>
        <source>vertical through {through}</source>
        <translation>vertical por {through}</translation>
    </message>
    <message>
        <source>vertical plane through {through}</source>
        <translation>plano vertical por {through}</translation>
    </message>
    <message>
        <source>horizontal plane through {through}</source>
        <translation>plano horizontal por {through}</translation>
    </message>
    <message>
        <source>X as {through}</source>
        <translation>X igual que {through}</translation>
    </message>
    <message>
        <source>Y as {through}</source>
        <translation>Y igual que {through}</translation>
    </message>
    <message>
        <source>Z as {through}</source>
        <translation>Z igual que {through}</translation>
    </message>
    <message>
        <source>on the floor</source>
        <translation>en el suelo</translation>
    </message>
    <message>
        <source>at known coordinates</source>
        <translation>en coordenadas conocidas</translation>
    </message>
    <message>
        <source>on a vertical line through another point</source>
        <translation>en una vertical por otro punto</translation>
    </message>
    <message>
        <source>on a vertical plane through two points</source>
        <translation>en un plano vertical por dos puntos</translation>
    </message>
    <message>
        <source>on a horizontal plane through another point</source>
        <translation>en un plano horizontal por otro punto</translation>
    </message>
    <message>
        <source>at the X of another point</source>
        <translation>en la X de otro punto</translation>
    </message>
    <message>
        <source>at the Y of another point</source>
        <translation>en la Y de otro punto</translation>
    </message>
    <message>
        <source>at the height Z of another point</source>
        <translation>a la altura Z de otro punto</translation>
    </message>
    <message>
        <source>principal point cx</source>
        <translation>punto principal cx</translation>
    </message>
    <message>
        <source>principal point cy</source>
        <translation>punto principal cy</translation>
    </message>
    <message>
        <source>radial distortion k1</source>
        <translation>distorsión radial k1</translation>
    </message>
    <message>
        <source>radial distortion k2</source>
        <translation>distorsión radial k2</translation>
    </message>
    <message>
        <source>axis</source>
        <translation>acimut</translation>
    </message>
    <message>
        <source>tilt</source>
        <translation>inclinación</translation>
    </message>
    <message>
        <source>swing</source>
        <translation>giro</translation>
    </message>
    <message>
        <source>label</source>
        <translation>etiqueta</translation>
    </message>
    <message>
        <source>id</source>
        <translation>id</translation>
    </message>
    <message>
        <source>kind</source>
        <translation>tipo</translation>
    </message>
    <message>
        <source>value</source>
        <translation>valor</translation>
    </message>
    <message>
        <source>σ</source>
        <translation>σ</translation>
    </message>
    <message>
        <source>95 % interval</source>
        <translation>IC 95 %</translation>
    </message>
    <message>
        <source>warnings</source>
        <translation>avisos</translation>
    </message>
    <message>
        <source>point</source>
        <translation>punto</translation>
    </message>
    <message>
        <source>constraint</source>
        <translation>restricción</translation>
    </message>
    <message>
        <source>image u, v (px)</source>
        <translation>imagen u, v (px)</translation>
    </message>
    <message>
        <source>X ± σ (m)</source>
        <translation>X ± σ (m)</translation>
    </message>
    <message>
        <source>Y ± σ (m)</source>
        <translation>Y ± σ (m)</translation>
    </message>
    <message>
        <source>Z ± σ (m)</source>
        <translation>Z ± σ (m)</translation>
    </message>
    <message>
        <source>between</source>
        <translation>entre</translation>
    </message>
    <message>
        <source>length</source>
        <translation>longitud</translation>
    </message>
    <message>
        <source>source</source>
        <translation>fuente</translation>
    </message>
    <message>
        <source>given</source>
        <translation>dato</translation>
    </message>
    <message>
        <source>computed</source>
        <translation>calculada</translation>
    </message>
    <message>
        <source>check</source>
        <translation>comprobación</translation>
    </message>
    <message>
        <source>OK</source>
        <translation>correcta</translation>
    </message>
    <message>
        <source>parameter</source>
        <translation>parámetro</translation>
    </message>
    <message>
        <source>how obtained</source>
        <translation>cómo se obtuvo</translation>
    </message>
    <message>
        <source>direction</source>
        <translation>dirección</translation>
    </message>
    <message>
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <source>y</source>
        <translation>y</translation>
    </message>
    <message>
        <source>σ x</source>
        <translation>σ x</translation>
    </message>
    <message>
        <source>σ y</source>
        <translation>σ y</translation>
    </message>
    <message>
        <source>correlation</source>
        <translation>correlación</translation>
    </message>
    <message>
        <source>lines kept</source>
        <translation>líneas conservadas</translation>
    </message>
    <message>
        <source>σ₀ (px)</source>
        <translation>σ₀ (px)</translation>
    </message>
    <message>
        <source>line</source>
        <translation>línea</translation>
    </message>
    <message>
        <source>residual</source>
        <translation>residuo</translation>
    </message>
    <message>
        <source>weight</source>
        <translation>peso</translation>
    </message>
    <message>
        <source>used</source>
        <translation>usada</translation>
    </message>
    <message>
        <source>n</source>
        <translation>n</translation>
    </message>
    <message>
        <source>mean</source>
        <translation>media</translation>
    </message>
    <message>
        <source>S</source>
        <translation>S</translation>
    </message>
    <message>
        <source>t</source>
        <translation>t</translation>
    </message>
    <message>
        <source>half-width</source>
        <translation>semiamplitud</translation>
    </message>
    <message>
        <source>discrepancy</source>
        <translation>discrepancia</translation>
    </message>
    <message>
        <source>not computed (see the warnings)</source>
        <translation>no calculado (véanse los avisos)</translation>
    </message>
    <message>
        <source>not recorded in the project</source>
        <translation>no consta en el proyecto</translation>
    </message>
    <message>
        <source>held</source>
        <translation>fijado</translation>
    </message>
    <message>
        <source>estimated</source>
        <translation>estimado</translation>
    </message>
    <message>
        <source>focal length f</source>
        <translation>distancia focal f</translation>
    </message>
    <message>
        <source>held at the image centre</source>
        <translation>fijado en el centro de la imagen</translation>
    </message>
    <message>
        <source>unknown: no scale</source>
        <translation>desconocido: sin escala</translation>
    </message>
    <message>
        <source>at infinity</source>
        <translation>en el infinito</translation>
    </message>
    <message>
        <source>held at 0</source>
        <translation>fijado en 0</translation>
    </message>
    <message>
        <source>given (exact)</source>
        <translation>dato (exacto)</translation>
    </message>
    <message>
        <source>assumed 0</source>
        <translation>supuesto 0</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>sí</translation>
    </message>
    <message>
        <source>rejected</source>
        <translation>rechazada</translation>
    </message>
    <message>
        <source>distance</source>
        <translation>distancia</translation>
    </message>
    <message>
        <source>height</source>
        <translation>altura</translation>
    </message>
    <message>
        <source>area</source>
        <translation>área</translation>
    </message>
    <message>
        <source>angle</source>
        <translation>ángulo</translation>
    </message>
    <message>
        <source>{u}, {v}</source>
        <translation>{u}; {v}</translation>
    </message>
    <message>
        <source>camera centre {axis}</source>
        <translation>centro de la cámara {axis}</translation>
    </message>
    <message>
        <source>{axis}: [{cells}]</source>
        <translation>{axis}: [{cells}]</translation>
    </message>
</context>
<context>
    <name>units</name>
    <message>
        <source>metre</source>
        <translation>metro</translation>
    </message>
    <message>
        <source>metres</source>
        <translation>metros</translation>
    </message>
    <message>
        <source>square metre</source>
        <translation>metro cuadrado</translation>
    </message>
    <message>
        <source>square metres</source>
        <translation>metros cuadrados</translation>
    </message>
    <message>
        <source>degree</source>
        <translation>grado</translation>
    </message>
    <message>
        <source>degrees</source>
        <translation>grados</translation>
    </message>
    <message>
        <source>pixel</source>
        <translation>píxel</translation>
    </message>
    <message>
        <source>pixels</source>
        <translation>píxeles</translation>
    </message>
    <message>
        <source>centimetre</source>
        <translation>centímetro</translation>
    </message>
    <message>
        <source>centimetres</source>
        <translation>centímetros</translation>
    </message>
    <message>
        <source>millimetre</source>
        <translation>milímetro</translation>
    </message>
    <message>
        <source>millimetres</source>
        <translation>milímetros</translation>
    </message>
    <message>
        <source>foot</source>
        <translation>pie</translation>
    </message>
    <message>
        <source>feet</source>
        <translation>pies</translation>
    </message>
    <message>
        <source>inch</source>
        <translation>pulgada</translation>
    </message>
    <message>
        <source>inches</source>
        <translation>pulgadas</translation>
    </message>
    <message>
        <source>square centimetre</source>
        <translation>centímetro cuadrado</translation>
    </message>
    <message>
        <source>square centimetres</source>
        <translation>centímetros cuadrados</translation>
    </message>
    <message>
        <source>square millimetre</source>
        <translation>milímetro cuadrado</translation>
    </message>
    <message>
        <source>square millimetres</source>
        <translation>milímetros cuadrados</translation>
    </message>
    <message>
        <source>square foot</source>
        <translation>pie cuadrado</translation>
    </message>
    <message>
        <source>square feet</source>
        <translation>pies cuadrados</translation>
    </message>
    <message>
        <source>square inch</source>
        <translation>pulgada cuadrada</translation>
    </message>
    <message>
        <source>square inches</source>
        <translation>pulgadas cuadradas</translation>
    </message>
    <message>
        <source>[{lo}, {hi}]</source>
        <translation>[{lo}; {hi}]</translation>
    </message>
</context>
</TS>
