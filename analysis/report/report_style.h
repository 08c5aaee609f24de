#pragma once
// The report page's stylesheet, inlined in its <head>: readable on screen, and on paper through
// @media print (no navigation chrome, figures and tables kept whole, the SYNTHETIC banner
// printed in colour).
namespace eglider {

const char* report_css();

}  // namespace eglider
