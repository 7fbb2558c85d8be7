"""Other engines and formats: MJCF export and the MuJoCo second opinion."""

__all__: list[str] = []
