#pragma once
// libxml2 loaded when the first DAVE-ML file is read, not when the program starts (issue #22,
// start-up): linking it made every process that links uavdyn (the CLI, the Python module, the
// tests) map and relocate libxml2 and ICU, about 2 ms of each start. Include this after libxml2's
// headers: it turns the calls that parse.cpp makes into calls through pointers from the library
// whose soname CMake found (UAVDYN_LIBXML2_SONAME), so the source keeps libxml2's own names.

#include <libxml/parser.h>
#include <libxml/tree.h>

#include "uavdyn/core/error.hpp"
#include "uavdyn/core/shared_library.hpp"

namespace uavdyn::libxml2 {

/// The libxml2 functions that parse.cpp uses, from the library.
struct Library {
  SharedLibrary so{UAVDYN_LIBXML2_SONAME};  ///< usable() when every symbol below was found
  decltype(&::xmlNewParserCtxt) NewParserCtxt = nullptr;
  decltype(&::xmlFreeParserCtxt) FreeParserCtxt = nullptr;
  decltype(&::xmlCtxtReadMemory) CtxtReadMemory = nullptr;
  decltype(&::xmlCtxtGetLastError) CtxtGetLastError = nullptr;
  decltype(&::xmlFreeDoc) FreeDoc = nullptr;
  decltype(&::xmlDocGetRootElement) DocGetRootElement = nullptr;
  decltype(&::xmlGetLineNo) GetLineNo = nullptr;
  decltype(&::xmlGetProp) GetProp = nullptr;
  xmlFreeFunc* Free = nullptr;  // the global variable xmlFree (the allocator's free)

  Library() {
    so.bind(NewParserCtxt, "xmlNewParserCtxt");
    so.bind(FreeParserCtxt, "xmlFreeParserCtxt");
    so.bind(CtxtReadMemory, "xmlCtxtReadMemory");
    so.bind(CtxtGetLastError, "xmlCtxtGetLastError");
    so.bind(FreeDoc, "xmlFreeDoc");
    so.bind(DocGetRootElement, "xmlDocGetRootElement");
    so.bind(GetLineNo, "xmlGetLineNo");
    so.bind(GetProp, "xmlGetProp");
    so.bind(Free, "xmlFree");
  }
};

/// The library, loaded on the first call (thread-safe); never unloaded.
inline const Library& library() {
  static const Library lib;
  return lib;
}

/// The library, or a ConfigError naming what could not be loaded.
inline const Library& loaded() {
  const Library& lib = library();
  if (!lib.so.usable()) {
    throw ConfigError("DAVE-ML: the XML reader (libxml2) cannot be loaded: " + lib.so.error());
  }
  return lib;
}

}  // namespace uavdyn::libxml2

// libxml2's names, through the loaded library.
#define xmlNewParserCtxt (::uavdyn::libxml2::loaded().NewParserCtxt)
#define xmlFreeParserCtxt (::uavdyn::libxml2::loaded().FreeParserCtxt)
#define xmlCtxtReadMemory (::uavdyn::libxml2::loaded().CtxtReadMemory)
#define xmlCtxtGetLastError (::uavdyn::libxml2::loaded().CtxtGetLastError)
#define xmlFreeDoc (::uavdyn::libxml2::loaded().FreeDoc)
#define xmlDocGetRootElement (::uavdyn::libxml2::loaded().DocGetRootElement)
#define xmlGetLineNo (::uavdyn::libxml2::loaded().GetLineNo)
#define xmlGetProp (::uavdyn::libxml2::loaded().GetProp)
#define xmlFree (*::uavdyn::libxml2::loaded().Free)
