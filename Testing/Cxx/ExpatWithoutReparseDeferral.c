/* Loaded with LD_PRELOAD, this makes today's expat parse as expat did before 2.6: every parser
 * created has reparse deferral off. The PointCloudIO.WithoutReparseDeferral test runs the VTP
 * tests under it, so that one machine checks the reader against both behaviours: that of Debian
 * 12's libexpat1 2.5.0-1+deb12u1 and that of 2.5.0-1+deb12u2 and later (CVE-2023-52425's fix).
 * On an expat without XML_SetReparseDeferralEnabled there is no deferral to turn off. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <expat.h>

typedef XML_Bool (*SetDeferral)(XML_Parser, XML_Bool);
typedef XML_Parser (*Create)(const XML_Char*);
typedef XML_Parser (*CreateNS)(const XML_Char*, XML_Char);

static XML_Parser WithoutDeferral(XML_Parser parser)
{
  SetDeferral set = (SetDeferral)dlsym(RTLD_NEXT, "XML_SetReparseDeferralEnabled");
  if (parser && set)
  {
    set(parser, XML_FALSE);
  }
  return parser;
}

XML_Parser XML_ParserCreate(const XML_Char* encoding)
{
  Create create = (Create)dlsym(RTLD_NEXT, "XML_ParserCreate");
  return WithoutDeferral(create(encoding));
}

XML_Parser XML_ParserCreateNS(const XML_Char* encoding, XML_Char separator)
{
  CreateNS create = (CreateNS)dlsym(RTLD_NEXT, "XML_ParserCreateNS");
  return WithoutDeferral(create(encoding, separator));
}
