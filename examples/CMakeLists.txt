# numbered examples
