def startle():
    """Startle: a sudden surprised flinch up and back, then settle."""
    set_body_pose(height=0.1, pitch=-0.3, speed_scale=1.0)
    translate(forward=-0.15, speed=0.8)
    wait(seconds=0.5)
    stand(speed_scale=0.4)
