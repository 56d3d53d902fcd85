// The view's caption stays in the top-left corner whatever the window's size, also when a resized window
// renders again without the view being asked.
#include "ui_test_support.h"

#include "ui/view/view_overlays.h"

#include <vtkActor2D.h>
#include <vtkActor2DCollection.h>
#include <vtkCoordinate.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>

#include <gtest/gtest.h>

#include <cstring>

namespace mv::ui {
namespace {

vtkTextActor* textActor(vtkRenderer* renderer, const char* text)
{
    vtkActor2DCollection* actors = renderer->GetActors2D();
    actors->InitTraversal();
    while (vtkActor2D* a = actors->GetNextActor2D())
        if (auto* t = vtkTextActor::SafeDownCast(a); t && t->GetInput() && std::strcmp(t->GetInput(), text) == 0)
            return t;
    return nullptr;
}

TEST(ViewOverlays, TheCaptionFollowsTheTopEdgeWhenTheWindowIsResized)
{
    test::ensureApplication();
    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    vtkNew<vtkRenderer> renderer;
    window->AddRenderer(renderer);
    window->SetSize(900, 700);
    ViewOverlays overlays(renderer);
    overlays.setCaption("frame 0");
    overlays.place();
    window->Render();
    vtkTextActor* caption = textActor(renderer, "frame 0");
    ASSERT_NE(caption, nullptr);
    const double gapBefore = 700 - caption->GetPositionCoordinate()->GetValue()[1];
    window->SetSize(900, 350); // as a window manager resizes: a render, and no place() from the view
    window->Render();
    const double gapAfter = 350 - caption->GetPositionCoordinate()->GetValue()[1];
    EXPECT_GT(gapAfter, 0);
    EXPECT_LE(gapAfter, gapBefore) << "the caption stayed where the taller window had its top";
}

} // namespace
} // namespace mv::ui
