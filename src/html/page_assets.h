#pragma once
// The stylesheet and script every bench HTML page inlines (the report's index.html, the history
// page): one look, and pages that work offline from any folder. The script sorts tables, draws
// the report's trajectory overview and opens a run's detail; it uses nothing but the DOM.
namespace bench {

const char* reportCss();
const char* reportScript();

}  // namespace bench
