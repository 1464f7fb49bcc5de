; Inno Setup 6 script: a per-user (no administrator rights) or machine-wide installer of the
; one-folder bundle built by installer\build_windows.ps1, which calls
;   iscc /DAppVersion=<version> /DRoot=<repository> installer\sv3dvision.iss
; The setup program is self-contained: it installs offline.
#ifndef AppVersion
  #define AppVersion "0.0.0"
#endif
#ifndef Root
  #define Root ".."
#endif

[Setup]
AppId={{6B0E6E0A-3D5B-4C8E-9B8E-5F3B2D1A9C47}
AppName=sv3dvision
AppVersion={#AppVersion}
AppPublisher=sv3dvision contributors
AppComments=Metric analysis of a scene from a single photograph
DefaultDirName={autopf}\sv3dvision
DefaultGroupName=sv3dvision
PrivilegesRequired=lowest
PrivilegesRequiredOverridesAllowed=dialog
ArchitecturesAllowed=x64compatible
ArchitecturesInstallIn64BitMode=x64compatible
OutputDir={#Root}\dist
OutputBaseFilename=sv3dvision-{#AppVersion}-setup
Compression=lzma2/max
SolidCompression=yes
WizardStyle=modern
ChangesAssociations=yes

[Files]
Source: "{#Root}\dist\sv3dvision\*"; DestDir: "{app}"; Flags: ignoreversion recursesubdirs createallsubdirs

[Icons]
; sv3dvision-gui.exe is the desktop application without a console window.
Name: "{group}\sv3dvision"; Filename: "{app}\sv3dvision-gui.exe"
Name: "{group}\sv3dvision sample project"; Filename: "{app}\sv3dvision-gui.exe"; Parameters: """{app}\_internal\resources\samples\room.project.json"""
Name: "{group}\Uninstall sv3dvision"; Filename: "{uninstallexe}"
Name: "{autodesktop}\sv3dvision"; Filename: "{app}\sv3dvision-gui.exe"; Tasks: desktopicon

[Tasks]
Name: "desktopicon"; Description: "Create a desktop shortcut"; Flags: unchecked
Name: "addtopath"; Description: "Add sv3dvision to PATH (command line: sv3dvision measure ...)"; Flags: unchecked

[Registry]
; "Open with" for project files (.json is too common to take over as the default).
Root: HKA; Subkey: "Software\Classes\Applications\sv3dvision-gui.exe\shell\open\command"; ValueType: string; ValueName: ""; ValueData: """{app}\sv3dvision-gui.exe"" ""%1"""; Flags: uninsdeletekey
Root: HKA; Subkey: "Software\Classes\.json\OpenWithList\sv3dvision-gui.exe"; Flags: uninsdeletekey
Root: HKCU; Subkey: "Environment"; ValueType: expandsz; ValueName: "Path"; ValueData: "{olddata};{app}"; Tasks: addtopath; Check: NeedsAddPath(ExpandConstant('{app}'))

[Code]
function NeedsAddPath(Param: string): Boolean;
var
  OrigPath: string;
begin
  if not RegQueryStringValue(HKEY_CURRENT_USER, 'Environment', 'Path', OrigPath) then
  begin
    Result := True;
    exit;
  end;
  Result := Pos(';' + Uppercase(Param) + ';', ';' + Uppercase(OrigPath) + ';') = 0;
end;
