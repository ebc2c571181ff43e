string path
string[] initial_states
string local_data
