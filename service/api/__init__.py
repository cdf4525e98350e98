"""The REST transport: FastAPI routers over the data plane, one per resource (routes/)."""
