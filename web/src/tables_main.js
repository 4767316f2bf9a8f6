// Entry of dist/tables.js: the pages without 3D views (a folder without meshes, paper/REPRODUCTION.html).
import { makeTablesSortable } from './tables.js';

makeTablesSortable(document);
