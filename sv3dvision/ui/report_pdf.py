"""Render a :class:`~sv3dvision.app.report.ReportContent` to PDF with Qt.

QTextDocument lays the HTML out on A4 pages (15 mm margins) and QPdfWriter paints them;
each page gets the footer ``content.page_text`` ("case · page n of N"). Tables repeat their
header row on every page they span (``<thead>`` sets QTextTableFormat.headerRowCount).

Text that can be checked: ligatures are switched off (OpenType features liga, clig, dlig
and hlig = 0), so every hash and number in the PDF's text layer is exactly the characters
printed -- by default Qt would turn the "ff", "fi", "fl" of a SHA-256 into U+FB00-FB02.

PDF/A: Qt's writer produces PDF/A-1b here (``PdfVersion_A1b``: fonts embedded, XMP metadata
with ``pdfaid:part=1``, an sRGB output intent, no transparency). It has not been checked
with a validator (veraPDF is not available offline). Metadata: Title, Author (the
examiner), Creator (program and version) and CreationDate by Qt; Subject (the case) is not
offered by QPdfWriter, so it is added by a standard incremental update of the Info
dictionary and the XMP packet (``dc:description``) after Qt has written the file.

The PDF is made in memory and written atomically (:mod:`sv3dvision.io.atomic`). Works
without a display with ``QT_QPA_PLATFORM=offscreen``.
"""

from __future__ import annotations

import os
import re
from dataclasses import replace
from pathlib import Path
from xml.sax.saxutils import escape

from PySide6.QtCore import QBuffer, QByteArray, QIODevice, QMarginsF, QRectF, QSizeF, Qt, QUrl
from PySide6.QtGui import (
    QFont,
    QGuiApplication,
    QImage,
    QPagedPaintDevice,
    QPageLayout,
    QPageSize,
    QPainter,
    QPdfWriter,
    QTextDocument,
)

from ..app.report import NEW_PAGE, ReportContent
from ..io.atomic import atomic_write_bytes

RESOLUTION_DPI = 96  # layout units = CSS-like pixels; images keep their own resolution
MARGIN_MM = 15.0
FOOTER_PX = 28
NO_LIGATURES = ("liga", "clig", "dlig", "hlig")


def printable_width_px() -> int:
    """Width of the text area of an A4 page in layout pixels (for the figure's width)."""
    return int((210.0 - 2 * MARGIN_MM) / 25.4 * RESOLUTION_DPI)


def _app():
    """The running application, else a QApplication (not a QGuiApplication: a later widget in
    the same process, e.g. the GUI's tests after a report, needs the widget kind)."""
    from PySide6.QtWidgets import QApplication

    return QGuiApplication.instance() or QApplication([])


def use_language(lang: str | None) -> str:
    """Write the report in ``lang`` (``report --lang``; None: the system's language, as the
    GUI's setting is not the command line's); returns the language in use."""
    from . import i18n

    _app()
    return i18n.install(i18n.choose_language(lang))


def without_ligatures(font: QFont) -> QFont:
    """A copy of ``font`` whose text is drawn letter by letter (no ligature glyphs)."""
    font = QFont(font)
    for tag in NO_LIGATURES:
        font.setFeature(QFont.Tag(tag), 0)
    return font


def split_pages(html: str) -> list[str]:
    """The report's HTML cut at each :data:`~sv3dvision.app.report.NEW_PAGE` marker into
    documents of their own (each with the head and its style), so that a section starts on
    a new page. (CSS page-break-before makes Qt draw the moved block also at the bottom of
    the previous page, invisibly clipped but present in the PDF's text layer.)"""
    chunks = html.split(NEW_PAGE)
    if len(chunks) == 1 or "<body>" not in html:
        return [html.replace(NEW_PAGE, "")]
    head, tail = html[: html.index("<body>") + len("<body>")], "</body></html>"
    return [
        c if c.endswith(tail) else c + tail for c in [chunks[0]] + [head + c for c in chunks[1:]]
    ]


def _document(writer: QPdfWriter, content: ReportContent, html: str, size: QSizeF) -> QTextDocument:
    doc = QTextDocument()
    doc.documentLayout().setPaintDevice(writer)
    doc.setDocumentMargin(0)  # the figures are as wide as the text area (printable_width_px)
    doc.setDefaultFont(without_ligatures(doc.defaultFont()))
    for name, png in content.images.items():
        if f'"{name}"' in html:
            doc.addResource(
                QTextDocument.ResourceType.ImageResource, QUrl(name), QImage.fromData(png)
            )
    doc.setHtml(html)
    doc.setPageSize(size)
    return doc


def pdf_bytes(content: ReportContent) -> bytes:
    _app()
    data = QByteArray()
    buf = QBuffer(data)
    buf.open(QIODevice.OpenModeFlag.WriteOnly)
    writer = QPdfWriter(buf)
    writer.setPdfVersion(QPagedPaintDevice.PdfVersion.PdfVersion_A1b)
    writer.setResolution(RESOLUTION_DPI)
    writer.setPageLayout(
        QPageLayout(
            QPageSize(QPageSize.PageSizeId.A4),
            QPageLayout.Orientation.Portrait,
            QMarginsF(MARGIN_MM, MARGIN_MM, MARGIN_MM, MARGIN_MM),
            QPageLayout.Unit.Millimeter,
        )
    )
    writer.setTitle(content.title)
    writer.setAuthor(content.author)
    writer.setCreator(content.creator or "sv3dvision")
    page = writer.pageLayout().paintRectPixels(RESOLUTION_DPI)
    w, h = float(page.width()), float(page.height() - FOOTER_PX)
    docs = [_document(writer, content, part, QSizeF(w, h)) for part in split_pages(content.html)]
    total = sum(d.pageCount() for d in docs)
    painter = QPainter(writer)
    try:
        font = without_ligatures(painter.font())
        font.setPointSizeF(8.0)
        n = 0
        for doc in docs:
            for i in range(doc.pageCount()):
                if n:
                    writer.newPage()
                n += 1
                painter.save()
                # an image moved to the next page is drawn from its block's top: keep it
                # off this page's bottom and footer
                painter.setClipRect(QRectF(0, 0, w, h))
                painter.translate(0, -i * h)
                doc.drawContents(painter, QRectF(0, i * h, w, h))
                painter.restore()
                painter.setFont(font)
                text = content.page_text.replace("{n}", str(n)).replace("{total}", str(total))
                painter.drawText(
                    QRectF(0, h + 6, w, FOOTER_PX - 6), int(Qt.AlignmentFlag.AlignHCenter), text
                )
    finally:
        painter.end()
    buf.close()
    pdf = bytes(data.data())
    return add_subject(pdf, content.subject) if content.subject else pdf


def _pdf_text(s: str) -> bytes:
    """A PDF text string: UTF-16BE with its byte-order mark, ( ) \\ escaped."""
    raw = b"\xfe\xff" + s.encode("utf-16-be")
    return b"(" + raw.replace(b"\\", b"\\\\").replace(b"(", b"\\(").replace(b")", b"\\)") + b")"


def add_subject(pdf: bytes, subject: str) -> bytes:
    """``pdf`` with ``/Subject`` in its Info dictionary and ``dc:description`` in its XMP
    packet (PDF/A keeps the two in agreement), appended as an incremental update: the bytes
    Qt wrote are kept unchanged, a new Info object, metadata stream, xref section and
    trailer (``/Prev`` pointing at Qt's) follow them. Returns ``pdf`` unchanged when its
    trailer is not the simple one Qt writes."""
    trailer = re.search(rb"trailer\s*<<(.*?)>>\s*startxref\s*(\d+)\s*%%EOF\s*$", pdf, re.S)
    if trailer is None:
        return pdf
    body, prev = trailer.group(1), int(trailer.group(2))
    info_ref = re.search(rb"/Info\s+(\d+)\s+0\s+R", body)
    root_ref = re.search(rb"/Root\s+(\d+)\s+0\s+R", body)
    size = re.search(rb"/Size\s+(\d+)", body)
    ids = re.search(rb"/ID\s*\[[^\]]*\]", body)
    if not (info_ref and root_ref and size):
        return pdf
    info_num = int(info_ref.group(1))
    info = re.search(rb"\n%d 0 obj\s*<<(.*?)>>\s*endobj" % info_num, pdf, re.S)
    if info is None:
        return pdf
    entries = re.sub(rb"/Subject\s*\((?:\\.|[^\\)])*\)\s*", b"", info.group(1))
    objects = [(info_num, b"<<" + entries.rstrip() + b"\n/Subject " + _pdf_text(subject) + b"\n>>")]
    catalog = re.search(rb"\n%d 0 obj\s*<<(.*?)>>\s*endobj" % int(root_ref.group(1)), pdf, re.S)
    meta_ref = catalog and re.search(rb"/Metadata\s+(\d+)\s+0\s+R", catalog.group(1))
    if meta_ref:
        meta_num = int(meta_ref.group(1))
        xmp = re.search(
            rb"\n%d 0 obj\s*<<[^>]*>>\s*stream\r?\n(.*?)\r?\nendstream" % meta_num, pdf, re.S
        )
        if xmp and b"</dc:creator>" in xmp.group(1):
            desc = (
                '<dc:description><rdf:Alt><rdf:li xml:lang="x-default">'
                f"{escape(subject)}</rdf:li></rdf:Alt></dc:description>"
            ).encode()
            packet = xmp.group(1).replace(b"</dc:creator>", b"</dc:creator>" + desc, 1)
            objects.append(
                (
                    meta_num,
                    b"<<\n/Type /Metadata /Subtype /XML\n/Length %d\n>>\n"
                    b"stream\n" % len(packet) + packet + b"\nendstream",
                )
            )
    out = bytearray(pdf if pdf.endswith(b"\n") else pdf + b"\n")
    offsets = []
    for num, obj in objects:
        offsets.append((num, len(out)))
        out += b"%d 0 obj\n" % num + obj + b"\nendobj\n"
    xref = len(out)
    out += b"xref\n"
    for num, off in sorted(offsets):
        out += b"%d 1\n%010d 00000 n \n" % (num, off)
    out += (
        b"trailer\n<<\n/Size "
        + size.group(1)
        + b"\n/Info %d 0 R\n/Root " % info_num
        + root_ref.group(1)
        + b" 0 R\n"
        + (ids.group(0) + b"\n" if ids else b"")
        + b"/Prev %d\n>>\nstartxref\n%d\n%%%%EOF\n" % (prev, xref)
    )
    return bytes(out)


def write_pdf(content: ReportContent, path: str | os.PathLike, footer: str | None = None) -> Path:
    """Write the PDF atomically. ``footer`` (older callers) replaces the text before the page
    number; by default the content's own footer (the case, else the image's name) is used."""
    path = Path(path)
    if footer is not None:
        from ..app.translate import translate

        content = replace(
            content,
            page_text=translate("report", "{footer} · page {n} of {total}").replace(
                "{footer}", footer
            )
            if footer
            else content.page_text,
        )
    atomic_write_bytes(path, pdf_bytes(content))
    return path
