string name
string value
string referent
