# Build the one-folder Windows bundle (dist\sv3dvision\sv3dvision.exe) and, when Inno Setup
# is installed, the installer dist\sv3dvision-<version>-setup.exe.
#
#   powershell -ExecutionPolicy Bypass -File installer\build_windows.ps1 [-Wheelhouse DIR] [-SkipSmoke]
#
# Needs Python 3.11+ (py launcher or python on PATH) and, for the setup program, Inno Setup 6
# (iscc.exe). Network is needed for the pip step only, unless -Wheelhouse points to wheels
# downloaded beforehand (installer\README.md, "wheelhouse"). The bundle needs neither.
param(
  [string]$Wheelhouse = "",
  [switch]$SkipSmoke,
  [string]$Python = ""
)
$ErrorActionPreference = "Stop"
$Root = Resolve-Path (Join-Path $PSScriptRoot "..")
Set-Location $Root
if (-not $Python) {
  if (Get-Command py -ErrorAction SilentlyContinue) { $Python = "py -3.11" } else { $Python = "python" }
}
$Venv = Join-Path $Root "build\installer-venv"
$PipArgs = @("-q")
if ($Wheelhouse) { $PipArgs += @("--no-index", "--find-links", (Resolve-Path $Wheelhouse)) }

Write-Host "== venv $Venv"
Invoke-Expression "$Python -m venv --clear `"$Venv`""
$Py = Join-Path $Venv "Scripts\python.exe"
& $Py -m pip install @PipArgs --upgrade pip
if ($LASTEXITCODE) { throw "pip failed" }
& $Py -m pip install @PipArgs "$Root[gui]" "pyinstaller>=6.6"
if ($LASTEXITCODE) { throw "pip failed" }

Write-Host "== pyinstaller"
if (Test-Path dist\sv3dvision) { Remove-Item -Recurse -Force dist\sv3dvision }
$t0 = Get-Date
& (Join-Path $Venv "Scripts\pyinstaller.exe") --noconfirm --clean --log-level WARN `
  --distpath "$Root\dist" --workpath "$Root\build\pyinstaller" "$Root\installer\sv3dvision.spec"
if ($LASTEXITCODE) { throw "pyinstaller failed" }
Write-Host ("built in {0:N0} s" -f ((Get-Date) - $t0).TotalSeconds)
$Version = & $Py -c "from importlib.metadata import version; print(version('sv3dvision'))"
$Size = (Get-ChildItem -Recurse dist\sv3dvision | Measure-Object -Sum Length).Sum / 1MB
Write-Host ("== bundle dist\sv3dvision: {0:N0} MB" -f $Size)

if (-not $SkipSmoke) {
  # The same checks as installer/smoke_test.sh (Windows has a display: no xvfb needed).
  $Exe = "dist\sv3dvision\sv3dvision.exe"
  $Sample = Get-ChildItem -Recurse dist\sv3dvision -Filter room.project.json | Select-Object -First 1
  $Tmp = Join-Path $env:TEMP ("sv3d-smoke-" + [guid]::NewGuid())
  New-Item -ItemType Directory $Tmp | Out-Null
  $t = Measure-Command { & $Exe --version }
  Write-Host ("smoke: --version in {0:N2} s" -f $t.TotalSeconds)
  & $Exe measure $Sample.FullName --json "$Tmp\measure.json"
  if ($LASTEXITCODE) { throw "smoke: measure failed" }
  $t = Measure-Command { & $Exe gui $Sample.FullName --screenshot "$Tmp\window.png" }
  if ($LASTEXITCODE -or -not (Test-Path "$Tmp\window.png")) { throw "smoke: gui --screenshot failed" }
  Write-Host ("smoke: gui --screenshot in {0:N2} s - passed" -f $t.TotalSeconds)
}

$Iscc = Get-Command iscc.exe -ErrorAction SilentlyContinue
if (-not $Iscc) { $Iscc = Get-Item "${env:ProgramFiles(x86)}\Inno Setup 6\ISCC.exe" -ErrorAction SilentlyContinue }
if ($Iscc) {
  & $Iscc.FullName /DAppVersion=$Version /DRoot="$Root" "$Root\installer\sv3dvision.iss"
  if ($LASTEXITCODE) { throw "Inno Setup failed" }
} else {
  Write-Host "Inno Setup 6 not found: the one-folder bundle is in dist\sv3dvision (zip it to ship it)"
}
