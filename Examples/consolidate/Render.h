// Off-screen PNG rendering of point clouds for the demo and the README picture. Needs an X
// display (under `xvfb-run -a -s -noreset` on a headless machine): ParaView's VTK is built
// without OSMesa/EGL.
#ifndef pcc_Render_h
#define pcc_Render_h

#include <string>
#include <vector>

class vtkPolyData;

namespace pcc::cli
{

struct Panel
{
  vtkPolyData* Points;
  std::string Title;
};

/// True when a rendering window can be opened (a DISPLAY is set).
bool CanRender();

/**
 * Renders the panels side by side with one shared camera and writes a PNG. Points marked in an
 * IsOutlier array are red; the others are shaded by eye-dome lighting. A panel with polygons
 * (a reference mesh) is drawn as a lit surface.
 */
void RenderPanels(const std::vector<Panel>& panels, const std::string& pngPath);

} // namespace pcc::cli

#endif
