// The dashboard page (served by bipedevo-dashboard).
import { injectStyles } from './styles.js';

injectStyles();
