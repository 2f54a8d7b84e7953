# Parameter names and the prefixes (dotted namespaces) among them.
string[] names
string[] prefixes
