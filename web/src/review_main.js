// Entry of dist/review.js: sortable tables and the 3D review panel of report.html.
import { makeTablesSortable } from './tables.js';
import { startReview } from './review.js';

makeTablesSortable(document);
startReview(document.getElementById('rgbd-review'), document.getElementById('rgbd-review-manifest'));
