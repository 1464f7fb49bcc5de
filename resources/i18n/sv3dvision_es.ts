<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es" sourcelanguage="en">
<context>
    <name>Dates</name>
    <message>
        <source>January</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>February</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>March</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>April</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>May</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>June</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>July</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>August</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>September</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>October</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>November</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>December</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>{year:04d}-{month:02d}-{day:02d}</source>
        <comment>a calendar date; {month_name} is the month in words (e.g. 18 de {month_name} de {year})</comment>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Exports</name>
    <message>
        <source>VRML 2.0, wireframe (.wrl)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>VRML 2.0, shaded (.wrl)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>VRML 2.0, textured (.wrl)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>glTF binary (.glb)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>glTF (.gltf)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>OBJ + MTL (.obj)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PLY (.ply)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measurements as CSV (.csv)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Whole solution as JSON (.json)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>… and %n more</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Replace %n existing file(s)?</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Replace the existing file {name}?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replace</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>FacesPanel</name>
    <message>
        <source>Planar faces recorded in the project and proposed from the points and the area measurements; tick or untick one to choose what is exported and shown in 3-D (recorded in the project, undoable)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Faces: the ticked ones are exported and shown in 3-D</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no solution yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>{kind}, %n corners, recorded</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>{kind}, %n corners, proposed</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>{face}: {details}
bounded by the photo&apos;s extent and the solved points; recorded by its id, its outline follows the solution</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>{face}: {details}
corners: {corners}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no face can be proposed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>floor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>horizontal</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>wall_X</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>wall_Y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>vertical</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>plane</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>GeometryPanel</name>
    <message>
        <source>All steps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>1. Lines of a direction meet at its vanishing point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>2. The vanishing points form a triangle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>3. Its altitudes meet at the principal point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>4. The horizon joins the horizontal vanishing points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>5. The focal length is the radius of the sphere of view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>f = {f} px (solved)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no camera yet: f assumed {factor} × image side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gaussian sphere: line normals; ■ directions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the geometry on the photo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No camera yet: at least two directions with two lines each are needed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the orthocentre of the VP triangle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>assumed (2-VP mode)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>known (locked)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Principal point ({cx}, {cy}) px is {how}; focal length f = {f} px, the radius of the sphere of view.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Language</name>
    <message>
        <source>System language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sv3dvision: no {lang} translation found; using English</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The language changes the next time sv3dvision starts.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>LineInspector</name>
    <message>
        <source>Line</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Length px</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Residual px</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Status</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Outliers (not in the solve)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Direction {axis}</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>{name} — %n line(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>{text}, RMS {rms} px</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>{text}, %n rejected by the fit</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>{text}, all used</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>outlier</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rejected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>used</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>{line}: {d} px from the vanishing point of {axis}; rejected by the robust fit (not used)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>{line}: {d} px from the vanishing point of {axis}; used in the fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Draw line</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drag on the photo to draw a new line of the chosen direction (L)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>direction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Selection:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Assign the selected lines to direction {axis}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Outlier</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Leave the selected lines out of the solve (kept, grey)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete the selected lines (Del)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Problems</name>
    <message>
        <source>{file}: the image file cannot be read, so the measurements cannot be checked against the photo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no SHA-256 is recorded for the image, so it cannot be verified (the file&apos;s SHA-256 is {found})</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the image file is not the one the project was made with: SHA-256 {found} found, {recorded} recorded</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Prompts</name>
    <message>
        <source>Images (*.jpg *.jpeg *.png *.tif *.tiff *.bmp *.webp);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The project has unsaved changes.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save them before closing it?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Face</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Name of the new face:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>An autosave file cannot be read.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>{error}

Delete it, or keep it to look at later ({path})?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>an unknown time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sv3dvision ended without saving {title}.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>this computer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Its changes were autosaved at {when} (UTC) on {host}.

The project file was saved again after that: the autosave may be older than the file.

Recover them? They will be shown as unsaved changes (Undo returns to the file).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Its changes were autosaved at {when} (UTC) on {host}.

Recover them? They will be shown as unsaved changes (Undo returns to the file).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recover</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Discard the changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Later</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The photo {name} is not where the project says.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Expected at {path}.

Locate it? The file you choose is checked against the SHA-256 the project recorded.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Locate…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Locate the photo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This file is not verified as the project&apos;s photo.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>{why}.

The positions in the project may not fit it. Use it anyway? The project will then record this file&apos;s SHA-256.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use this file anyway</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose another file</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ReportDialog</name>
    <message>
        <source>Report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>e.g. 2024-0173</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>e.g. Height of the person in photo 12</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>name of the examiner</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Case</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Title</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Examiner</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose the PDF…</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>SessionGuard</name>
    <message>
        <source>Recovered the autosaved changes: save to keep them</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>{message}. Save and reopen the project to show it.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>SolveScheduler</name>
    <message>
        <source>the solver failed unexpectedly; please report this: {error}</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>View3D</name>
    <message>
        <source>Mode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Overview</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>From behind the camera</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Camera</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>From the camera: the photo lines up with the 3-D scene</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Along X</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Along Y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>From above</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Planes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>floor, walls and measured polygons reconstructed from the photo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>wireframe</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>shaded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>textured</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>report</name>
    <message>
        <source>page {n} of {total}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>INTEGRITY CHECK FAILED</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The results below must not be relied on until the photograph is verified against its recorded SHA-256.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The scene&apos;s three edge directions X, Y (horizontal) and Z (vertical) are taken as mutually perpendicular (a Manhattan scene); the floor is the plane Z = 0.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>integrity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Photogrammetric measurement report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the image file is the one the project was made with</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>FAILED: see the box above and the warnings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Signature</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Date</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The principal point was given by the user and held fixed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the camera is not known</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>right</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>warning</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>X lines</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Y lines</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Z lines</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>measurement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reference (dashed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>point (white ring)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Case</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Examiner</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Organisation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Date and time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Program</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Image file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Image size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SHA-256 (recorded)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SHA-256 (found)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Integrity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Warnings and problems</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measurements</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>image not available</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Figure 1. The photograph with what was used</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference distances</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>3-D points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Method and assumptions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reproducibility</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Project file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SHA-256 of the project file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Command that reproduces the numbers</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Audit-log entry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Attestation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Only two vanishing points were usable: the principal point is assumed at the centre of the image.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The principal point was estimated as the orthocentre of the vanishing-point triangle; the pixels are assumed square, without skew.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No lens distortion was entered: the lens is assumed free of distortion (k1 = k2 = 0).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Legend:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>image not readable</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Figure 2. The points of each measurement, zoomed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vanishing points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Repeated measurements</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not known</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lines extracted automatically</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Appendix. Vanishing directions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>3-VP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>2-VP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>known intrinsics</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Horizon</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>{date} {time} {zone} ({offset})</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Each point of a measurement in a window of 96 × 96 pixels of the photograph, enlarged three times without smoothing: the thin cross is the exact position where the point was placed, the orange lines the measurement&apos;s segments.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>None: the photograph was verified and the solve reported no warnings or problems.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>u, v: image position in pixels; X, Y, Z and their σ in metres (world frame, Z up, floor Z = 0).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Position in undistorted pixels with the σ and correlation of its 2 × 2 covariance. Covariance of each homogeneous unit vector (3 × 3, rows):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mean, standard deviation S, Student quantile t(n−1, 0.975) and the prediction half-width (1 + 1/n)^½ S t of the repeated takes; discrepancy = mean − reference value.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I made the measurements in this report with the program, the photograph and the project file identified above, by the method and under the assumptions stated. The numbers can be reproduced with the command above.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Single-image photogrammetry. Three families of parallel scene edges give three vanishing points (weighted least squares on homogeneous lines, robust reweighting); the camera&apos;s focal length and principal point follow from the vanishing points (self-calibration), its orientation from their directions. The camera position and the scale come from the reference distance(s) by Gauss–Markov least squares. Each measured point is the intersection of its image ray with a known plane or line (floor, wall, vertical through a point). Lens distortion is modelled by OpenCV&apos;s radial k1, k2. The standard deviation σ of every result is propagated to first order from the uncertainties of the vanishing points, the clicked points (σ = {sigma_px} px) and the reference lengths; the 95 % interval is value ± 1.96 σ. Values are given with σ to two significant digits and rounded to the same decimal.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The points are constrained as: {kinds}. Each constraint is an assumption about the scene (for example that a point lies on the floor).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The focal length was given: {f} px.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The radial distortion was estimated from the lines: k1 = {k1}, k2 = {k2}.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The radial distortion was given and taken as exact: k1 = {k1}, k2 = {k2}.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The horizon is the line in the photograph at the height of the camera&apos;s eye: scene points on it are as high above the floor as the camera. Its position shows how the camera was tilted, its slope how the camera was rolled. Heights are counted in pixels downwards from the top row of pixels of the photograph (row 0).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The horizon is the line in the photograph at the height of the camera&apos;s eye: scene points on it are as high above the floor as the camera. Its position shows how the camera was tilted, its slope how the camera was rolled. Heights are counted in pixels downwards from the top row of pixels of the photograph (row 0) in the photograph corrected for lens distortion.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The horizon&apos;s height at the edges of the photograph cannot be given: {reason}.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>At the {side} edge (column {u}) the horizon is at a height of {v} px.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>At the {side} edge (column {u}) the horizon is at a height of {v} px, with a standard deviation of {s} px: with 95 % confidence it lies between {lo} px and {hi} px.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The horizon lies {position}: it is outside the photograph and was found by extending the lines of the scene.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No uncertainty can be given for these heights: {reason}.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>{where}: </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>{w} × {h} px</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reference {length}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drawn where they were placed on the photograph. Only the vanishing lines kept by the fit are drawn ({kept} of {total}); every line, with its residual, is in the appendix.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Labels left out to avoid overlaps: {names}.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>{n} labels were left out to avoid overlaps; every name and value is in the tables.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Camera ({mode} calibration)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>{axes} (the same on every run: fixed seed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Direction {axis}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All {n} lines of direction {axis}, numbered as in the table; kept lines in colour, rejected ones dashed grey. Lengths and residuals (the distance of a line from the vanishing point&apos;s direction) in pixels; the weight is the line&apos;s weight in the final fit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>{footer} · page {n} of {total}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--strict: {where}: {message}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>floor (Z = 0)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>known coordinates</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>vertical through {through}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>vertical plane through {through}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>horizontal plane through {through}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>X as {through}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Y as {through}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Z as {through}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>on the floor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>at known coordinates</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>on a vertical line through another point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>on a vertical plane through two points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>on a horizontal plane through another point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>at the X of another point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>at the Y of another point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>at the height Z of another point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>label</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>id</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>kind</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>σ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>95 % interval</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>warnings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>constraint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>image u, v (px)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>X ± σ (m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Y ± σ (m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Z ± σ (m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>between</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>source</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>given</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>parameter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>how obtained</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>direction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>σ x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>σ y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>correlation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>lines kept</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>σ₀ (px)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>line</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>residual</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>weight</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>used</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>n</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mean</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>S</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>t</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>half-width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>discrepancy</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not computed (see the warnings)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not recorded in the project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>held</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>estimated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>focal length f</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>held at the image centre</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown: no scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>at infinity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>held at 0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>given (exact)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>assumed 0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>yes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rejected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>area</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>{u}, {v}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>camera centre {axis}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>{axis}: [{cells}]</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>units</name>
    <message>
        <source>metre</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>metres</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>square metre</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>square metres</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>degree</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>degrees</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pixel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pixels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>[{lo}, {hi}]</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
