"""Render a :class:`~sv3dvision.io.report_content.ReportContent` to PDF with Qt.

QTextDocument lays the HTML out on A4 pages (15 mm margins) and QPdfWriter paints them;
each page gets a footer "case · page i of n". The PDF is made in memory and written
atomically (:mod:`sv3dvision.io.atomic`). Works without a display with
``QT_QPA_PLATFORM=offscreen``.
"""
from __future__ import annotations

import os
from pathlib import Path

from PySide6.QtCore import QBuffer, QByteArray, QIODevice, QMarginsF, QRectF, QSizeF, Qt, QUrl
from PySide6.QtGui import (QFont, QGuiApplication, QImage, QPageLayout, QPageSize, QPainter,
                           QPdfWriter, QTextDocument)

from ..io.atomic import atomic_write_bytes
from ..io.report_content import ReportContent

RESOLUTION_DPI = 96  # layout units = CSS-like pixels; images keep their own resolution
MARGIN_MM = 15.0
FOOTER_PX = 28


def printable_width_px() -> int:
    """Width of the text area of an A4 page in layout pixels (for the figure's width)."""
    return int((210.0 - 2 * MARGIN_MM) / 25.4 * RESOLUTION_DPI)


def _app():
    return QGuiApplication.instance() or QGuiApplication([])


def pdf_bytes(content: ReportContent, footer: str = "") -> bytes:
    _app()
    data = QByteArray()
    buf = QBuffer(data)
    buf.open(QIODevice.OpenModeFlag.WriteOnly)
    writer = QPdfWriter(buf)
    writer.setResolution(RESOLUTION_DPI)
    writer.setPageLayout(QPageLayout(QPageSize(QPageSize.PageSizeId.A4), QPageLayout.Orientation.Portrait,
                                     QMarginsF(MARGIN_MM, MARGIN_MM, MARGIN_MM, MARGIN_MM),
                                     QPageLayout.Unit.Millimeter))
    writer.setTitle(content.title)
    writer.setCreator("sv3dvision")
    doc = QTextDocument()
    doc.documentLayout().setPaintDevice(writer)
    for name, png in content.images.items():
        doc.addResource(QTextDocument.ResourceType.ImageResource, QUrl(name), QImage.fromData(png))
    doc.setHtml(content.html)
    page = writer.pageLayout().paintRectPixels(RESOLUTION_DPI)
    w, h = float(page.width()), float(page.height() - FOOTER_PX)
    doc.setPageSize(QSizeF(w, h))
    n = doc.pageCount()
    painter = QPainter(writer)
    try:
        font = QFont(painter.font())
        font.setPointSizeF(8.0)
        for i in range(n):
            if i:
                writer.newPage()
            painter.save()
            painter.translate(0, -i * h)
            doc.drawContents(painter, QRectF(0, i * h, w, h))
            painter.restore()
            painter.setFont(font)
            text = (f"{footer} · " if footer else "") + f"page {i + 1} of {n}"
            painter.drawText(QRectF(0, h + 6, w, FOOTER_PX - 6), int(Qt.AlignmentFlag.AlignHCenter), text)
    finally:
        painter.end()
    buf.close()
    return bytes(data.data())


def write_pdf(content: ReportContent, path: str | os.PathLike, footer: str = "") -> Path:
    path = Path(path)
    atomic_write_bytes(path, pdf_bytes(content, footer))
    return path
