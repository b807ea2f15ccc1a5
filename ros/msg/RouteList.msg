# Every route of the map folder; latched, sent again after every pass.
Header header
RouteInfo[] routes
