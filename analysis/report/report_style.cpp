#include "analysis/report/report_style.h"

namespace eglider {

const char* report_css() {
  // System font stacks only: nothing is fetched. No '<' or '&' so the page stays well-formed XML.
  return R"css(
:root { color-scheme: light; }
body { font-family: system-ui, -apple-system, "Segoe UI", Roboto, "Helvetica Neue", Arial,
       sans-serif; color: #1b1b1b; background: #fff; line-height: 1.45; max-width: 1180px;
       margin: 0 auto; padding: 1rem 1.5rem 3rem; }
h1 { font-size: 1.7rem; margin: 0.6rem 0 0.2rem; }
h2 { font-size: 1.35rem; border-bottom: 2px solid #d0d0d0; padding-bottom: 0.2rem;
     margin-top: 2.2rem; }
h3 { font-size: 1.1rem; margin: 1rem 0 0.3rem; }
.subtitle { color: #555; margin: 0 0 0.8rem; font-size: 0.92rem; }
.synthetic-banner { border: 3px solid #d55e00; background: #fff1e6; color: #7a2e00;
                    padding: 0.7rem 1rem; margin: 0.8rem 0 1rem; font-size: 1.05rem; }
.synthetic-banner strong { letter-spacing: 0.06em; }
nav.toc { border: 1px solid #d0d0d0; background: #fafafa; padding: 0.4rem 1.2rem;
          margin: 1rem 0; }
nav.toc h2 { border: none; margin: 0.3rem 0; font-size: 1.05rem; }
nav.toc ol { margin: 0.2rem 0 0.4rem; padding-left: 1.4rem; columns: 2; }
nav.toc a { color: #0b5394; text-decoration: none; }
.headline { font-size: 1.1rem; }
.data-warning { border-left: 4px solid #d55e00; background: #fff1e6; padding: 0.3rem 0.7rem; }
.description { font-style: italic; color: #333; }
table { border-collapse: collapse; margin: 0.6rem 0 1rem; font-size: 0.9rem; }
caption { text-align: left; font-weight: 600; padding: 0.2rem 0; }
th, td { border: 1px solid #d0d0d0; padding: 0.2rem 0.55rem; text-align: left;
         vertical-align: top; }
thead th { background: #f0f0f0; }
table.settings th { background: #f6f6f6; font-weight: 600; white-space: nowrap; }
td.num, th.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
figure { margin: 0.8rem 0 1.2rem; display: inline-block; vertical-align: top;
         max-width: 100%; }
figure svg { max-width: 100%; height: auto; display: block; }
figcaption { font-size: 0.85rem; color: #333; max-width: 640px; margin-top: 0.2rem; }
.figure-row figure { margin-right: 1rem; }
.figure-grid figure { width: 460px; margin-right: 1rem; }
.figure-grid figcaption { max-width: 460px; }
pre { background: #f6f6f6; border: 1px solid #d0d0d0; padding: 0.5rem 0.7rem;
      overflow-x: auto; font-size: 0.82rem; white-space: pre-wrap; word-break: break-all; }
footer { margin-top: 3rem; color: #666; font-size: 0.8rem; border-top: 1px solid #d0d0d0;
         padding-top: 0.5rem; }
@page { size: A4; margin: 14mm 12mm; }
@media print {
  body { max-width: none; padding: 0; font-size: 10pt; }
  nav.toc { break-after: page; }
  nav.toc a { color: inherit; }
  h2 { break-after: avoid; }
  section { break-before: page; }
  figure, table, pre.command { break-inside: avoid; }
  figure svg { max-width: 100%; }
  .synthetic-banner { -webkit-print-color-adjust: exact; print-color-adjust: exact; }
  pre { white-space: pre-wrap; }
}
)css";
}

}  // namespace eglider
