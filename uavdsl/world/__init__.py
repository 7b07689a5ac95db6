"""The plain-Python world model of spec section 3: motion, radio contact, pictures, metrics."""
