def t_shuffle_forward_back_three():
    """Half-metre strides each way (wrong distance)."""
    for i in range(3):
        walk(distance=0.5)
        walk(distance=-0.5)
