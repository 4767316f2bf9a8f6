#pragma once
// The review page's style sheet and scripts, compiled in from web/dist/ (the committed esbuild output of
// web/src/; CTest web.bundle_matches_lockfile rebuilds it from web/package-lock.json and compares the
// bytes). The definitions are generated at build time (cmake/embed_web_assets.cmake), so a page written by
// an installed rgbd-bench needs no source tree and no Node.

namespace rgbd {

extern const char* const kPageCss;   ///< web/dist/page.css
extern const char* const kTablesJs;  ///< web/dist/tables.js: sortable tables
extern const char* const kReviewJs;  ///< web/dist/review.js: the same and the 3D review panel (three.js)

}  // namespace rgbd
